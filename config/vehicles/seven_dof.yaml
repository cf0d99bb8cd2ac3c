# 7-DOF vehicle (docs/model-7dof.md): the default twin-track vehicle's mass and geometry
# (ctu_twintrack / Init_car.m) on the 7-DOF model. Units are in the key names; SI otherwise.
model: seven_dof
name: ctu_car_7dof
wheel_set: four_wheels      # four_wheels | single_rear_wheel (the text's case, seven_dof_text.yaml)
mass_kg: 1300
yaw_inertia_kgm2: 1400      # I_z
cg_to_front_axle_m: 1.3725  # l_f (wheelbase 2.745 m, CG centred)
cg_to_rear_axle_m: 1.3725   # l_r
track_m: 1.7                # d
cg_height_m: 0.5            # h_g: not in Init_car.m; a typical saloon value (stated, not measured)
# lateral_transfer_front_share: 0.5   # optional; default l_r / L as in eqs. 11, 12
wheel:
  radius_m: 0.33            # R_wheel
  rolling_radius_m: 0.33    # R_eff (optional, default radius_m)
  inertia_kgm2: 1.0         # I_omega
rolling_resistance: 0.0113  # f of eq. 4 (optional, default 0)
aero:                       # optional, not in the 7-DOF text; the twin-track vehicle's drag
  drag_area_m2: 0.36        # Cd 0.18 * A 2.0 m^2
  air_density_kgpm3: 1.22
tire:
  type: magic_formula       # eqs. 14, 15, D scaled by Fz / nominal_load_N
  nominal_load_N: 4000
  # Simplified Pacejka constants of the original (spec README). B of Fy is positive here:
  # slip angles follow ISO-W, so forces are restoring (the original's -8.11 used the opposite sign).
  longitudinal: {B: 7.0, C: 1.6, D_N: 8600, E: -0.5}
  lateral: {B: 8.11, C: 1.3, D_N: 7800, E: 0.2}
  friction_ellipse: true    # (Fx/Dx)^2 + (Fy/Dy)^2 <= 1 (optional, default true)
powertrain:                 # optional (default: no limits); the twin-track file's keys and chain:
  driven_wheels: [fl, fr, rl, rr]     # power limit -> rate limit -> saturation (powertrain.hpp)
  max_torque_front_Nm: 1200           # per wheel
  max_torque_rear_Nm: 2000
  torque_rate_limit_Nmps: 60000
  power_limit_mode: per_wheel         # per_wheel or per_axle
  power_limit_front_W: 150000
  power_limit_rear_W: 200000
low_speed_mps: 0.5          # slip denominators held at >= this speed (optional, default 0.5)
max_substep_s: 0.001        # longest internal RK4 step, <= 0.002 (optional, default 0.001)
imu_position_m: [0.0, 0.0, 0.0]   # accelerometer position from the CG, body axes (optional)
