# hil-sim default configuration: the signal map between config/hil.dbc and the
# vehicle model, the loop and the bus. Paths are relative to this file.
# Every key is described in docs/rt.md ("Signal map reference").
dbc: hil.dbc
vehicle: vehicles/ctu_twintrack.yaml
initial_speed_mps: 0.0
road_friction: 1.0                   # scales the tires' friction: 0.3 wet/snow, 0.1 ice

loop:
  period_us: 1000                    # 100 us works too
  priority: 80                       # SCHED_FIFO priority; 0: normal scheduling
  # cpu: 1                           # pin the loop thread to this CPU
  fault_after_consecutive_misses: 10 # deadlines missed in a row -> SimState Fault (latched)
  max_step_periods: 10               # catch-up after a miss: model steps of at most this many periods

can:
  interface: vcan0

nodes:
  simulator: SIM                     # the DBC node whose messages hil-sim sends
  simulated: [GW]                    # restbus: every message of these nodes is sent too

fallback:                            # what an input does while its message is in timeout
  torque_ramp_Nm_per_s: 2.0e6        # drive torque ramps to 0 at this rate: 2000 Nm (full
                                     # scale) in 1 ms, so torque is 0 within timeout + 1 period
  brake: hold                        # hold | release | apply
  brake_apply_Nm: 0                  # the brake torque for brake: apply
                                     # (steering always holds its last value)

inputs:                              # ECU -> SIM; bit i of InputsTimedOut is inputs[i]
  - message: ECU_TorqueCmd
    # timeout_ms: 35                 # default: 3.5 cycle times (GenMsgCycleTime): two
                                     # lost frames, and the next up to half a cycle late
    # max_counter_jump 3: two lost frames between two received ones are no error.
    # sync_frames (default 1): after the first frame, a timeout or a jump, frames in a row
    # with a moving counter needed before data is applied; a repeated counter never is.
    e2e: {algorithm: crc8_sae_j1850, counter: TorqueCmd_Counter, checksum: TorqueCmd_CRC,
          max_counter_jump: 3}
    signals:
      - {signal: TorqueCmd_FL, input: drive_torque_fl}
      - {signal: TorqueCmd_FR, input: drive_torque_fr}
      - {signal: TorqueCmd_RL, input: drive_torque_rl}
      - {signal: TorqueCmd_RR, input: drive_torque_rr}
  - message: ECU_BrakeCmd
    e2e: {algorithm: autosar_profile1, counter: BrakeCmd_Counter, checksum: BrakeCmd_CRC,
          data_id: 0x0101, max_counter_jump: 3}
    signals:
      - {signal: BrakeCmd_FL, input: brake_torque_fl}
      - {signal: BrakeCmd_FR, input: brake_torque_fr}
      - {signal: BrakeCmd_RL, input: brake_torque_rl}
      - {signal: BrakeCmd_RR, input: brake_torque_rr}
  - message: ECU_SteerCmd
    e2e: {algorithm: autosar_profile2, counter: SteerCmd_Counter, checksum: SteerCmd_CRC,
          data_id_list: [0x10, 0x11, 0x12, 0x13, 0x14, 0x15, 0x16, 0x17,
                         0x18, 0x19, 0x1A, 0x1B, 0x1C, 0x1D, 0x1E, 0x1F],
          max_counter_jump: 3}
    signals:
      - {signal: SteerCmd_Mode, input: steer_mode}        # 0 front only, 1 front and rear, 2 hold
      - {signal: SteerCmd_FrontAngle, input: steer_front} # both front road wheels
      - {signal: SteerCmd_RearAngle, input: steer_rear}   # both rear road wheels

outputs:                             # SIM -> ECU, and the restbus
  - message: SIM_WheelSpeeds
    # cycle_ms: 10                   # default: GenMsgCycleTime
    # phase_ms: 0                    # default: staggered, one period per message
    e2e: {algorithm: crc8_sae_j1850, counter: WheelSpeeds_Counter, checksum: WheelSpeeds_CRC}
    signals:
      - {signal: WheelSpeed_FL, output: wheel_speed_fl}
      - {signal: WheelSpeed_FR, output: wheel_speed_fr}
      - {signal: WheelSpeed_RL, output: wheel_speed_rl}
      - {signal: WheelSpeed_RR, output: wheel_speed_rr}
  - message: SIM_Imu1
    e2e: {algorithm: crc8_sae_j1850, counter: Imu1_Counter, checksum: Imu1_CRC}
    signals:
      # Sensor realism, per signal, in the signal's unit:
      #   {..., bias: 0.05, noise_std: 0.02, seed: 7, delay_ticks: 2}
      - {signal: Imu_AccelX, output: accel_x}
      - {signal: Imu_AccelY, output: accel_y}
      - {signal: Imu_YawRate, output: yaw_rate}
  - message: SIM_Imu2
    e2e: {algorithm: crc8_sae_j1850, counter: Imu2_Counter, checksum: Imu2_CRC}
    signals:
      - {signal: Imu_AccelZ, output: accel_z}
      - {signal: Imu_RollRate, output: roll_rate}
      - {signal: Imu_PitchRate, output: pitch_rate}
  - message: SIM_VehicleState
    e2e: {counter: VehicleState_Counter}
    signals:
      - {signal: VehicleSpeed, output: vehicle_speed}
      - {signal: Heading, output: yaw}
      - {signal: RollAngle, output: roll}
      - {signal: PitchAngle, output: pitch}
  - message: SIM_Status
    e2e: {counter: SimStatus_Counter}
    signals:
      - {signal: EchoCounter, output: echo_counter, echo: ECU_TorqueCmd}
      - {signal: SimState, output: sim_state}
      - {signal: TickCounter, output: tick_counter}
      - {signal: DeadlineMisses, output: deadline_misses}
      - {signal: RxRejected, output: rx_rejected}
      - {signal: LoopLatencyMax, output: loop_latency_max}
      - {signal: InputsTimedOut, output: inputs_timed_out}
  - message: GW_VehicleInfo          # restbus: signals at GenSigStartValue
    e2e: {counter: GW_Counter}
