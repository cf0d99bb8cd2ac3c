# The 7-DOF text's own case (seven-dof-model.txt): wheels fl, fr and one rear wheel r on the
# centre line carrying the whole rear-axle load (eq. 13), no friction ellipse, no drag, no drive
# limits. The rear wheel takes the mean of the rl/rr steering inputs and the sum of their
# torques; steer the rear wheels to reproduce the text (its delta acts on the rear wheel only).
model: seven_dof
name: seven_dof_text
wheel_set: single_rear_wheel
mass_kg: 1300
yaw_inertia_kgm2: 1400
cg_to_front_axle_m: 1.3725
cg_to_rear_axle_m: 1.3725
track_m: 1.7
cg_height_m: 0.5
wheel:
  radius_m: 0.33
  inertia_kgm2: 1.0
rolling_resistance: 0.0     # the text allows it to be ignored
tire:
  nominal_load_N: 4000
  longitudinal: {B: 7.0, C: 1.6, D_N: 8600, E: -0.5}
  lateral: {B: 8.11, C: 1.3, D_N: 7800, E: 0.2}
  friction_ellipse: false   # the text's eqs. 14, 15 are independent
