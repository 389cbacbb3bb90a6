# A small study for the round trips (threads, resume, shards, Slurm, GNU parallel): the
# thesis's single pendulum balanced from 0.1 rad for 2 s, 4 x 3 points x 2 seeds = 24 runs.
name: roundtrip
spec: ../../../examples/furuta_single.yaml
controller: balance
duration: 2
seed: 7
seeds: 2
sensors: {noise: 0.001, counts: 512}
actuator: {noise: 0.01}
axes:
  - {set: counts, values: [64, 256, 1024, 4096]}
  - {set: sensor_noise, values: [0.001, 0.01, 0.1]}
success: {band: 0.05, hold: 0.5}
