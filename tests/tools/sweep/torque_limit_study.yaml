# A known answer (sweep_known_answer_test): the single pendulum balanced from 0.1 rad with
# torque limits from far too little to the motor's 5 N m; 6 limits x 8 seeds, 3 s each.
name: torque_limit
spec: ../../../examples/furuta_single.yaml
controller: balance
duration: 3
seed: 3
seeds: 8
sensors: {noise: 0.001, counts: 1024}
actuator: {noise: 0.01}
axes:
  - {set: torque_limit, values: [0.003, 0.01, 0.03, 0.3, 1, 5]}
success: {band: 0.05, hold: 1}
