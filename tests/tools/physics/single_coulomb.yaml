# The single Furuta pendulum of examples/furuta_single.yaml with the friction model of real
# rigs on both joints: viscous, smoothed Coulomb and a constant torque offset
# (docs/spec-format.md, "Friction"). The arm uses a parameter for its smoothing velocity and
# a negative offset; the pendulum the default smoothing written as a number, and an offset
# given by a derived parameter.
name: single_coulomb
description: Single rotary inverted pendulum with Coulomb friction and torque offsets
convention: standard
gravity: g
parameters:
  g:  {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  tau_max: {value: 5, unit: N*m, description: motor torque limit (saturation)}
  m1: {value: 0.5, unit: kg, description: arm mass}
  m2: {value: 0.1, unit: kg, description: pendulum mass}
  a0: {value: 0.3, unit: m, description: arm length from the motor axis to the pendulum pivot}
  d0: {value: 0.1, unit: m, description: height of the pendulum pivot above the arm}
  a1: {value: 0.6, unit: m, description: pendulum length}
  l1: {value: 0.3, unit: m, description: pivot to pendulum centre of mass}
  b1: {value: 0.1, unit: N*m*s/rad, description: arm viscous friction}
  b2: {value: 1e-3, unit: N*m*s/rad, description: pendulum viscous friction}
  fc1: {value: 0.2, unit: N*m, description: arm Coulomb friction}
  fc2: {value: 0.01, unit: N*m, description: pendulum Coulomb friction}
  v1: {value: 0.05, unit: rad/s, description: arm friction smoothing velocity}
  tau01: {value: -0.03, unit: N*m, description: arm torque offset}
  tau02: {value: "fc2/4", unit: N*m, description: pendulum torque offset}
  I1: {value: "m1*(2*a0)^2/12", unit: kg*m^2, description: arm inertia about its centre of mass}
  I2: {value: "m2*a1^2/12", unit: kg*m^2, description: pendulum inertia about its centre of mass}
dh:
  - name: theta1
    type: revolute
    actuated: true
    a: a0
    alpha: -90deg
    friction: {viscous: b1, coulomb: fc1, smoothing: v1, offset: tau01}
    link: {mass: m1, com: [-a0, 0, 0], inertia: {xx: 0, yy: I1, zz: I1}}
  - name: pivot
    type: fixed
    a: d0
    alpha: -90deg
    theta: -90deg
  - name: theta2
    type: revolute
    a: a1
    friction:
      viscous: b2
      coulomb: fc2
      smoothing: 0.01
      offset: tau02
    link: {mass: m2, com: ["l1 - a1", 0, 0], inertia: {xx: 0, yy: I2, zz: I2}}
sensors:
  - {joint: theta1, counts_per_rev: 512}
  - {joint: theta2, counts_per_rev: 512}
actuator:
  joint: theta1
  torque_limit: tau_max
