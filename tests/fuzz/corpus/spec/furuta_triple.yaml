# Triple rotary (Furuta) inverted pendulum: the thesis's double pendulum with a third link.
#
# The arm and the first two links are the thesis's (ch. 2). The third link is not from the
# thesis; its values are chosen in the same style: a 0.6 m slender bar with its centre of
# mass at the middle, half the mass of the link below it (0.05 kg), and the same viscous
# friction as the other joints (0.1 N*m*s/rad).
#
# DH table (standard convention, A = Rz(theta) Tz(d) Tx(a) Rx(alpha)):
#   row     a    d   alpha    theta
#   theta1  a0   0   -90deg   q1          motor arm, about the vertical z0
#   pivot   d0   0   -90deg   -90deg      fixed: re-orients the axes, lifts the pivot by d0
#   theta2  a1   0   0        q2          first pendulum link; q2 = 0 upright
#   theta3  a2   0   0        q3          second link, relative to the first
#   theta4  a3   0   0        q4          third link, relative to the second
#
# Bodies are slender bars along their frame's x axis, each frame at the bar's far end, so a
# link's centre of mass is at (l - a, 0, 0) and its inertia about the centre of mass is
# diag(0, m a^2/12, m a^2/12); the balanced arm's centre of mass is on the motor axis.
name: furuta_triple
description: Triple rotary inverted pendulum (thesis double pendulum plus a third link)
convention: standard
gravity: g
parameters:
  g:  {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  tau_max: {value: 5, unit: N*m, description: motor torque limit (saturation)}
  m1: {value: 0.5, unit: kg, description: arm mass}
  m2: {value: 0.2, unit: kg, description: first pendulum link mass}
  m3: {value: 0.1, unit: kg, description: second pendulum link mass}
  m4: {value: 0.05, unit: kg, description: third pendulum link mass}
  a0: {value: 0.3, unit: m, description: "arm length from the motor axis to the pendulum pivot (arm is 2*a0 long, balanced)"}
  d0: {value: 0.1, unit: m, description: height of the pendulum pivot above the arm}
  a1: {value: 0.6, unit: m, description: first pendulum link length}
  l1: {value: 0.3, unit: m, description: pivot to first link centre of mass}
  a2: {value: 0.6, unit: m, description: second pendulum link length}
  l2: {value: 0.3, unit: m, description: joint to second link centre of mass}
  a3: {value: 0.6, unit: m, description: third pendulum link length}
  l3: {value: 0.3, unit: m, description: joint to third link centre of mass}
  b1: {value: 0.1, unit: N*m*s/rad, description: arm viscous friction}
  b2: {value: 0.1, unit: N*m*s/rad, description: first link viscous friction}
  b3: {value: 0.1, unit: N*m*s/rad, description: second link viscous friction}
  b4: {value: 0.1, unit: N*m*s/rad, description: third link viscous friction}
  I1: {value: "m1*(2*a0)^2/12", unit: kg*m^2, description: arm inertia about its centre of mass}
  I2: {value: "m2*a1^2/12", unit: kg*m^2, description: first link inertia about its centre of mass}
  I3: {value: "m3*a2^2/12", unit: kg*m^2, description: second link inertia about its centre of mass}
  I4: {value: "m4*a3^2/12", unit: kg*m^2, description: third link inertia about its centre of mass}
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
  - name: theta3
    type: revolute
    a: a2
    friction: b3
    link: {mass: m3, com: ["l2 - a2", 0, 0], inertia: {xx: 0, yy: I3, zz: I3}}
  - name: theta4
    type: revolute
    a: a3
    friction: b4
    link: {mass: m4, com: ["l3 - a3", 0, 0], inertia: {xx: 0, yy: I4, zz: I4}}
sensors:
  - {joint: theta1, counts_per_rev: 1024}
  - {joint: theta2, counts_per_rev: 1024}
  - {joint: theta3, counts_per_rev: 1024}
  - {joint: theta4, counts_per_rev: 1024}
# Magmotor S28-150 (thesis appendix A); the torque saturates at 5 N*m.
actuator:
  joint: theta1
  torque_limit: tau_max
  motor: {kt: 0.03757, resistance: 0.064, kv: 254, supply_voltage: 24, no_load_current: 3.4}
