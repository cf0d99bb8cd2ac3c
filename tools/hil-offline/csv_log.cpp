#include "csv_log.hpp"

#include <stdexcept>

namespace hil::offline {
namespace {

constexpr const char* kWheelNames[model::kWheelCount] = {"fl", "fr", "rl", "rr"};

void write_header(std::FILE* f) {
  std::fputs("time_s", f);
  for (const char* channel : {"steer_rad", "drive_cmd_Nm", "brake_cmd_Nm"}) {
    for (const char* w : kWheelNames) std::fprintf(f, ",%s_%s", channel, w);
  }
  std::fputs(
      ",x_m,y_m,roll_rad,pitch_rad,yaw_rad,vx_mps,vy_mps,vz_mps,roll_rate_radps,"
      "pitch_rate_radps,yaw_rate_radps,speed_mps,imu_fx_mps2,imu_fy_mps2,imu_fz_mps2",
      f);
  for (const char* channel : {"omega_radps", "wheel_speed_mps", "kappa", "alpha_rad", "Fz_N",
                              "Fx_N", "Fy_N", "Mz_Nm", "drive_Nm", "brake_Nm"}) {
    for (const char* w : kWheelNames) std::fprintf(f, ",%s_%s", channel, w);
  }
  std::fputc('\n', f);
}

}  // namespace

CsvLog::CsvLog(const std::string& path) : path_(path) {
  if (path == "-") {
    file_ = stdout;
  } else {
    file_ = std::fopen(path.c_str(), "w");
    owned_ = true;
    if (!file_) throw std::runtime_error("cannot write '" + path + "'");
  }
  write_header(file_);
}

CsvLog::~CsvLog() {
  if (owned_ && file_) std::fclose(file_);
}

void CsvLog::write(const model::VehicleInputs& in, const model::VehicleOutputs& o) {
  std::FILE* f = file_;
  std::fprintf(f, "%.6f", o.time_s);
  for (const auto* channel : {&in.steer_angle_rad, &in.drive_torque_Nm, &in.brake_torque_Nm}) {
    for (double v : *channel) std::fprintf(f, ",%.9g", v);
  }
  const double body[] = {o.position_earth_m.x(),
                         o.position_earth_m.y(),
                         o.euler_rad.x(),
                         o.euler_rad.y(),
                         o.euler_rad.z(),
                         o.velocity_body_mps.x(),
                         o.velocity_body_mps.y(),
                         o.velocity_body_mps.z(),
                         o.angular_rate_body_radps.x(),
                         o.angular_rate_body_radps.y(),
                         o.angular_rate_body_radps.z(),
                         o.speed_over_ground_mps,
                         o.imu_specific_force_mps2.x(),
                         o.imu_specific_force_mps2.y(),
                         o.imu_specific_force_mps2.z()};
  for (double v : body) std::fprintf(f, ",%.9g", v);
  using W = model::WheelOutputs;
  for (double W::*field :
       {&W::omega_radps, &W::speed_mps, &W::slip_ratio, &W::slip_angle_rad, &W::Fz_N, &W::Fx_N,
        &W::Fy_N, &W::Mz_Nm, &W::drive_torque_Nm, &W::brake_torque_Nm}) {
    for (const W& w : o.wheel) std::fprintf(f, ",%.9g", w.*field);
  }
  std::fputc('\n', f);
}

void CsvLog::close() {
  if (!file_) return;
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_);
  if (owned_) std::fclose(file_);
  file_ = nullptr;
  if (failed) throw std::runtime_error("writing '" + path_ + "' failed");
}

}  // namespace hil::offline
