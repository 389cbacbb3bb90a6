# The thesis's single pendulum (examples/furuta_single.yaml) balanced by LQR on an EKF, from
# 0.1 rad on the pendulum, for 10 s: does it stay up with coarse encoders, noisy readings and
# a model whose masses are 10 % off? 6 encoder resolutions x 6 sensor noises x 3 mass errors
# (arm and pendulum mass of the plant together), 8 seeds each: 864 runs.
#   furuta sweep examples/sweeps/single_encoders_noise_mass.yaml -o single_sweep
name: single_encoders_noise_mass
description: LQR + EKF balance of the thesis's single pendulum over encoder resolution, sensor noise and mass error
spec: ../furuta_single.yaml
controller: balance
duration: 10
sample_period: 0.01
seed: 1
seeds: 8
sensors: {noise: 0.001, counts: 512}
actuator: {noise: 0.01}
axes:
  - {set: counts, values: [32, 48, 64, 128, 512, 4096]}
  - {set: sensor_noise, values: [0.001, 0.01, 0.02, 0.03, 0.05, 0.07]}
  - {set: [m1, m2], name: mass_error, as: relative, values: [-0.1, 0, 0.1]}
success:
  band: 0.1      # rad: the pendulum within 0.1 rad of upright ...
  hold: 5        # ... over the last 5 s
  max_torque: 5  # N m: and the command within the motor's limit
plot: {x: counts, y: sensor_noise, facet: mass_error}
