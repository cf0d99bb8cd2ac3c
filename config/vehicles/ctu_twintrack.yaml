# The original CTU-FEE TwinTrack vehicle (Init_car.m), twin-track 16-state model.
# SI units, the unit is in each key's name. Body axes: x forward, y left, z up, origin
# at the centre of gravity (CG). docs/model.md explains every parameter's role.
model: twin_track
name: CTU-FEE TwinTrack (Init_car.m)

body:
  mass_kg: 1300
  inertia_kgm2: [200, 1300, 1400]     # Jxx, Jyy, Jzz (or three rows of three)
  wheelbase_m: 2.745
  cg_to_front_axle_m: 1.3725          # Lf (Lr = wheelbase - Lf)
  cg_to_left_track_m: 0.85            # Sl
  cg_to_right_track_m: 0.85           # Sr
  cg_to_spring_anchor_m: 0.25         # h: spring anchors at z = -h below the CG
  imu_position_m: [0.0, 0.0, 0.0]     # accelerometer mounting point relative to the CG
  gravity_mps2: 9.81

aero:
  drag_coefficient: 0.18
  frontal_area_m2: 2.0
  air_density_kgpm3: 1.22
  centre_of_pressure_m: [0.0, 0.0, 0.0]   # r_a relative to the CG

suspension:
  spring_free_length_m: 0.30          # anchor to wheel centre, unloaded (not in the text)
  spring_stiffness_front_Npm: 30000   # per corner
  spring_stiffness_rear_Npm: 40000
  damping_front_Nspm: 8000
  damping_rear_Nspm: 8000

wheels:
  radius_m: 0.33
  inertia_kgm2: 1.0
  rolling_resistance_coefficient: 0.0113

powertrain:
  driven_wheels: [fl, fr, rl, rr]     # any subset of fl, fr, rl, rr
  max_torque_front_Nm: 1200           # per wheel
  max_torque_rear_Nm: 2000
  torque_rate_limit_Nmps: 60000
  power_limit_mode: per_wheel         # per_wheel: limits below per wheel; per_axle: per axle
  power_limit_front_W: 150000
  power_limit_rear_W: 200000

steering:                             # the actuator in front of the road-wheel angle input
  ratio: 12
  max_handwheel_angle_deg: 720
  max_handwheel_rate_degps: 25000

tire_transient:                       # the low-speed method (docs/model.md): not in the text
  relaxation_length_x_m: 0.2
  relaxation_length_y_m: 0.4
  low_speed_damping_x_s_per_m: 0.05
  low_speed_damping_y_s_per_m: 0.1
  fade_speed_mps: 3.0

integration:
  max_substep_s: 0.001                # RK4 step bound; step(dt) sub-steps to it
  max_step_s: 1.0                     # a longer dt (stalled loop) is rejected

# Simplified Pacejka of the original: constant B, C, D, E; D at nominal_load_N and
# scaled by Fz / nominal_load_N. The original's negative B for Fy and Mz came from its
# slip-angle sign; the model uses |B| with ISO-W signs (restoring Fy, aligning Mz).
tire:
  type: simplified
  nominal_load_N: 4000
  Fx: {B: 7, C: 1.6, D: 8600, E: -0.5}
  Fy: {B: -8.11, C: 1.3, D: 7800, E: 0.2}
  Mz: {B: -15.11, C: 1.4413, D: 369.9, E: 0.22279}

# PAC2002 (MF-Tyre 5.2) of the original instead: replace the tire mapping above by
#tire:
#  type: pac2002
#  file: ../tires/ctu_rimac_275_35R20.tir
# A different rear tire may be given as tire_rear (same keys as tire).
