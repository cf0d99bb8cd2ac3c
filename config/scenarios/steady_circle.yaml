# Steady-state circle (ISO 4138 constant radius): 100 m to the left at 15 m/s (a_y 2.25 m/s^2),
# steering by a PI on the yaw rate v / R, speed by a PI.
name: steady_circle
duration_s: 20.0
initial_speed_mps: 15.0
steering:
  shape: circle
  wheels: front
  radius_m: 100
  direction: left
  control: yaw_rate               # or constant_angle with angle_deg
  feedforward_wheelbase_m: 2.745  # kinematic angle L / R added to the PI
  kp_rad_per_radps: 0.3
  ki_rad_per_rad: 0.6
  max_angle_deg: 30
longitudinal:
  mode: speed_hold
  target_speed_mps: 15.0
  kp_Nm_per_mps: 800
  ki_Nm_per_m: 200
  driven: rear
