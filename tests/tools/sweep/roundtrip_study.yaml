# Stand-in for the round-trip tests' study until the study format of `furuta sweep` is settled:
# the single pendulum's swing-up from a few initial angles.
model: ../../../examples/furuta_single.yaml
runs:
  initial_angle: [2.8, 2.9, 3.0, 3.1]
