# Step steer (ISO 7401 style) at 80 km/h: speed held, then the throttle frozen at the step.
name: step_steer
duration_s: 6.0
initial_speed_mps: 22.222      # 80 km/h
steering:
  shape: step
  wheels: front
  start_s: 1.0
  steering_wheel_angle_deg: 16   # road wheel 16 / 12 = 1.33 deg: about 4 m/s^2 here
  steering_ratio: 12
  ramp_time_s: 0.05              # 320 deg/s at the steering wheel
longitudinal:
  mode: speed_hold
  kp_Nm_per_mps: 800
  ki_Nm_per_m: 200
  until_s: 1.0                   # then hold the throttle (torque) constant
  after: freeze
  driven: rear
