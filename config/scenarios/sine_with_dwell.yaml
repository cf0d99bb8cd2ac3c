# Sine with dwell (FMVSS 126 S7.9) at 80 km/h: 0.7 Hz sine, the second peak held 500 ms,
# throttle released at the start of the steering.
name: sine_with_dwell
duration_s: 5.0
initial_speed_mps: 22.222      # 80 km/h
steering:
  shape: sine_with_dwell
  wheels: front
  start_s: 1.0
  steering_wheel_amplitude_deg: 90   # FMVSS steps A = 1.5 .. 6.5 x the 0.3 g angle
  steering_ratio: 12
  direction: left                    # first half-wave to the left
  frequency_hz: 0.7
  dwell_s: 0.5
longitudinal:
  mode: speed_hold
  kp_Nm_per_mps: 800
  ki_Nm_per_m: 200
  until_s: 1.0
  after: coast
  driven: rear
