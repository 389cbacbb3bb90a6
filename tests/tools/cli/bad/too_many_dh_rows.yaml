# The 12-link chain of `furuta chain --links 12` with one fixed row more: 15 DH rows, one
# past the limit.
# Rotary (Furuta) pendulum with 12 pendulum links, written by make_n_link_spec(12).
# Slender bars along their frames' x axes; theta = 0 is upright for every link.
name: furuta_chain12
description: Rotary inverted pendulum with 12 pendulum links (slender bars)
convention: standard
gravity: g
parameters:
  g:   {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  m1:  {value: 0.5, unit: kg, description: arm mass}
  m2:  {value: 0.2, unit: kg, description: pendulum link 1 mass}
  m3:  {value: 0.14, unit: kg, description: pendulum link 2 mass}
  m4:  {value: 0.1, unit: kg, description: pendulum link 3 mass}
  m5:  {value: 0.07, unit: kg, description: pendulum link 4 mass}
  m6:  {value: 0.05, unit: kg, description: pendulum link 5 mass}
  m7:  {value: 0.035, unit: kg, description: pendulum link 6 mass}
  m8:  {value: 0.025, unit: kg, description: pendulum link 7 mass}
  m9:  {value: 0.018, unit: kg, description: pendulum link 8 mass}
  m10: {value: 0.013, unit: kg, description: pendulum link 9 mass}
  m11: {value: 0.009, unit: kg, description: pendulum link 10 mass}
  m12: {value: 0.0065, unit: kg, description: pendulum link 11 mass}
  m13: {value: 0.0045, unit: kg, description: pendulum link 12 mass}
  a0:  {value: 0.3, unit: m, description: "arm length from the motor axis to the pendulum pivot (arm is 2*a0 long, balanced)"}
  d0:  {value: 0.1, unit: m, description: height of the pendulum pivot above the arm}
  a1:  {value: 0.6, unit: m, description: pendulum link 1 length}
  l1:  {value: 0.3, unit: m, description: pendulum link 1 pivot to centre of mass}
  a2:  {value: 0.5, unit: m, description: pendulum link 2 length}
  l2:  {value: 0.25, unit: m, description: pendulum link 2 pivot to centre of mass}
  a3:  {value: 0.4, unit: m, description: pendulum link 3 length}
  l3:  {value: 0.2, unit: m, description: pendulum link 3 pivot to centre of mass}
  a4:  {value: 0.35, unit: m, description: pendulum link 4 length}
  l4:  {value: 0.175, unit: m, description: pendulum link 4 pivot to centre of mass}
  a5:  {value: 0.3, unit: m, description: pendulum link 5 length}
  l5:  {value: 0.15, unit: m, description: pendulum link 5 pivot to centre of mass}
  a6:  {value: 0.25, unit: m, description: pendulum link 6 length}
  l6:  {value: 0.125, unit: m, description: pendulum link 6 pivot to centre of mass}
  a7:  {value: 0.2, unit: m, description: pendulum link 7 length}
  l7:  {value: 0.1, unit: m, description: pendulum link 7 pivot to centre of mass}
  a8:  {value: 0.18, unit: m, description: pendulum link 8 length}
  l8:  {value: 0.09, unit: m, description: pendulum link 8 pivot to centre of mass}
  a9:  {value: 0.16, unit: m, description: pendulum link 9 length}
  l9:  {value: 0.08, unit: m, description: pendulum link 9 pivot to centre of mass}
  a10: {value: 0.14, unit: m, description: pendulum link 10 length}
  l10: {value: 0.07, unit: m, description: pendulum link 10 pivot to centre of mass}
  a11: {value: 0.12, unit: m, description: pendulum link 11 length}
  l11: {value: 0.06, unit: m, description: pendulum link 11 pivot to centre of mass}
  a12: {value: 0.1, unit: m, description: pendulum link 12 length}
  l12: {value: 0.05, unit: m, description: pendulum link 12 pivot to centre of mass}
  b1:  {value: 0.1, unit: N*m*s/rad, description: arm viscous friction}
  b2:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 1 viscous friction}
  b3:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 2 viscous friction}
  b4:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 3 viscous friction}
  b5:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 4 viscous friction}
  b6:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 5 viscous friction}
  b7:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 6 viscous friction}
  b8:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 7 viscous friction}
  b9:  {value: 0.01, unit: N*m*s/rad, description: pendulum joint 8 viscous friction}
  b10: {value: 0.01, unit: N*m*s/rad, description: pendulum joint 9 viscous friction}
  b11: {value: 0.01, unit: N*m*s/rad, description: pendulum joint 10 viscous friction}
  b12: {value: 0.01, unit: N*m*s/rad, description: pendulum joint 11 viscous friction}
  b13: {value: 0.01, unit: N*m*s/rad, description: pendulum joint 12 viscous friction}
  I1:  {value: "m1*(2*a0)^2/12", unit: kg*m^2, description: arm inertia about its centre of mass}
  I2:  {value: "m2*a1^2/12", unit: kg*m^2, description: pendulum link 1 inertia about its centre of mass}
  I3:  {value: "m3*a2^2/12", unit: kg*m^2, description: pendulum link 2 inertia about its centre of mass}
  I4:  {value: "m4*a3^2/12", unit: kg*m^2, description: pendulum link 3 inertia about its centre of mass}
  I5:  {value: "m5*a4^2/12", unit: kg*m^2, description: pendulum link 4 inertia about its centre of mass}
  I6:  {value: "m6*a5^2/12", unit: kg*m^2, description: pendulum link 5 inertia about its centre of mass}
  I7:  {value: "m7*a6^2/12", unit: kg*m^2, description: pendulum link 6 inertia about its centre of mass}
  I8:  {value: "m8*a7^2/12", unit: kg*m^2, description: pendulum link 7 inertia about its centre of mass}
  I9:  {value: "m9*a8^2/12", unit: kg*m^2, description: pendulum link 8 inertia about its centre of mass}
  I10: {value: "m10*a9^2/12", unit: kg*m^2, description: pendulum link 9 inertia about its centre of mass}
  I11: {value: "m11*a10^2/12", unit: kg*m^2, description: pendulum link 10 inertia about its centre of mass}
  I12: {value: "m12*a11^2/12", unit: kg*m^2, description: pendulum link 11 inertia about its centre of mass}
  I13: {value: "m13*a12^2/12", unit: kg*m^2, description: pendulum link 12 inertia about its centre of mass}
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
  - name: theta5
    type: revolute
    a: a4
    friction: b5
    link: {mass: m5, com: ["l4 - a4", 0, 0], inertia: {xx: 0, yy: I5, zz: I5}}
  - name: theta6
    type: revolute
    a: a5
    friction: b6
    link: {mass: m6, com: ["l5 - a5", 0, 0], inertia: {xx: 0, yy: I6, zz: I6}}
  - name: theta7
    type: revolute
    a: a6
    friction: b7
    link: {mass: m7, com: ["l6 - a6", 0, 0], inertia: {xx: 0, yy: I7, zz: I7}}
  - name: theta8
    type: revolute
    a: a7
    friction: b8
    link: {mass: m8, com: ["l7 - a7", 0, 0], inertia: {xx: 0, yy: I8, zz: I8}}
  - name: theta9
    type: revolute
    a: a8
    friction: b9
    link: {mass: m9, com: ["l8 - a8", 0, 0], inertia: {xx: 0, yy: I9, zz: I9}}
  - name: theta10
    type: revolute
    a: a9
    friction: b10
    link: {mass: m10, com: ["l9 - a9", 0, 0], inertia: {xx: 0, yy: I10, zz: I10}}
  - name: theta11
    type: revolute
    a: a10
    friction: b11
    link: {mass: m11, com: ["l10 - a10", 0, 0], inertia: {xx: 0, yy: I11, zz: I11}}
  - name: theta12
    type: revolute
    a: a11
    friction: b12
    link: {mass: m12, com: ["l11 - a11", 0, 0], inertia: {xx: 0, yy: I12, zz: I12}}
  - name: theta13
    type: revolute
    a: a12
    friction: b13
    link: {mass: m13, com: ["l12 - a12", 0, 0], inertia: {xx: 0, yy: I13, zz: I13}}
  - {name: extra, type: fixed, a: 0.01}
sensors:
  - {joint: theta1, counts_per_rev: 1024}
  - {joint: theta2, counts_per_rev: 1024}
  - {joint: theta3, counts_per_rev: 1024}
  - {joint: theta4, counts_per_rev: 1024}
  - {joint: theta5, counts_per_rev: 1024}
  - {joint: theta6, counts_per_rev: 1024}
  - {joint: theta7, counts_per_rev: 1024}
  - {joint: theta8, counts_per_rev: 1024}
  - {joint: theta9, counts_per_rev: 1024}
  - {joint: theta10, counts_per_rev: 1024}
  - {joint: theta11, counts_per_rev: 1024}
  - {joint: theta12, counts_per_rev: 1024}
  - {joint: theta13, counts_per_rev: 1024}
actuator:
  joint: theta1
  torque_limit: 5
  motor: {kt: 0.03757, resistance: 0.064, kv: 254, supply_voltage: 24, no_load_current: 3.4}

# expect: 76:1 dh
