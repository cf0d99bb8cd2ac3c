# Brake from 100 km/h to standstill and hold: brake torque per wheel, ramped in 0.2 s.
name: brake_to_stop
duration_s: 8.0
initial_speed_mps: 27.778      # 100 km/h
longitudinal:
  mode: brake_to_stop
  start_s: 1.0
  ramp_time_s: 0.2
  brake_torque_Nm: {front: 1200, rear: 700}
