# Single rotary (Furuta) inverted pendulum: the thesis's model and parameters (ch. 2).
#
# DH table (standard convention, A = Rz(theta) Tz(d) Tx(a) Rx(alpha)):
#   row     a    d   alpha    theta
#   theta1  a0   0   -90deg   q1          motor arm, about the vertical z0
#   pivot   d0   0   -90deg   -90deg      fixed: re-orients the axes, lifts the pivot by d0
#   theta2  a1   0   0        q2          pendulum; q2 = 0 upright, q2 = pi hanging down
#
# Bodies are slender bars along their frame's x axis. Frame 1 sits at the end of the arm
# (x1 along the arm), so the balanced arm's centre of mass is at (-a0, 0, 0); frame 3 sits
# at the pendulum's tip (x3 along the pendulum), so its centre of mass is at (l1 - a1, 0, 0).
# Inertia about the centre of mass: diag(0, m L^2/12, m L^2/12).
name: furuta_single
description: Single rotary inverted pendulum (thesis parameters)
convention: standard
gravity: g
parameters:
  g:  {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  tau_max: {value: 5, unit: N*m, description: motor torque limit (saturation)}
  m1: {value: "((10^1000)^1000)^1000", unit: kg, description: arm mass}
  m2: {value: 0.1, unit: kg, description: pendulum mass}
  a0: {value: 0.3, unit: m, description: "arm length from the motor axis to the pendulum pivot (arm is 2*a0 long, balanced)"}
  d0: {value: 0.1, unit: m, description: height of the pendulum pivot above the arm}
  a1: {value: 0.6, unit: m, description: pendulum length}
  l1: {value: 0.3, unit: m, description: pivot to pendulum centre of mass}
  b1: {value: 0.1, unit: N*m*s/rad, description: arm viscous friction}
  b2: {value: 1e-6, unit: N*m*s/rad, description: pendulum viscous friction}
  I1: {value: "m1*(2*a0)^2/12", unit: kg*m^2, description: arm inertia about its centre of mass}
  I2: {value: "m2*a1^2/12", unit: kg*m^2, description: pendulum inertia about its centre of mass}
dh:
  - name: theta1
    type: revolute
    actuated: true
    a: a0
    alpha: -90deg
    friction: b1
    link: {mass: m1, com: [-a0, 0, 0], inertia: {xx: 0, yy: I1, zz: I1}}
  - name: pivot
    type: fixed
    a: d0
    alpha: -90deg
    theta: -90deg
  - name: theta2
    type: revolute
    a: a1
    friction: b2
    link: {mass: m2, com: ["l1 - a1", 0, 0], inertia: {xx: 0, yy: I2, zz: I2}}
# Incremental encoders, 512 counts per revolution (quantisation 2*pi/512).
sensors:
  - {joint: theta1, counts_per_rev: 512}
  - {joint: theta2, counts_per_rev: 512}
# Magmotor S28-150 (thesis appendix A); the torque saturates at 5 N*m.
actuator:
  joint: theta1
  torque_limit: tau_max
  motor: {kt: 0.03757, resistance: 0.064, kv: 254, supply_voltage: 24, no_load_current: 3.4}
