# Launch from standstill with full torque on the rear wheels (the vehicle's drive limits apply).
name: launch
duration_s: 8.0
initial_speed_mps: 0.0
longitudinal:
  mode: launch
  start_s: 0.5
  ramp_time_s: 0.0
  drive_torque_Nm: {rear: 2000}
