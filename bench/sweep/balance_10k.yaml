# The speed benchmark of furuta sweep (bench/sweep/run.sh, docs/benchmarks.md): 10,000
# ten-second balance runs of the thesis's single pendulum (LQR + EKF, 512-count encoders,
# sigma_w = 0.01 N m) over 10 sensor noises x 1,000 seeds.
name: balance_10k
spec: ../../examples/furuta_single.yaml
controller: balance
duration: 10
seed: 1
seeds: 1000
sensors: {counts: 512}
actuator: {noise: 0.01}
axes:
  - {set: sensor_noise, range: {from: 0.0001, to: 0.01, count: 10, scale: log}}
success: {band: 0.05, hold: 5}
