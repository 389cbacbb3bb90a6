# The single Furuta pendulum of examples/furuta_single.yaml for identification tests, made
# so that every base parameter is non-zero: bars of finite thickness (radius r, so no
# principal moment is zero), a motor hub on the arm (I_hub), a pendulum whose centre of mass
# is off its axis (cy, cz) and whose inertia has products (Pxy, Pxz, Pyz), Coulomb friction
# with a smooth sign (v = 0.5 rad/s) and a torque offset on both joints.
name: furuta_single_friction
description: Single rotary pendulum with Coulomb friction and offsets (identification tests)
convention: standard
gravity: g
parameters:
  g:  {value: 9.81, unit: m/s^2}
  tau_max: {value: 5, unit: N*m}
  m1: {value: 0.5, unit: kg}
  m2: {value: 0.1, unit: kg}
  a0: {value: 0.3, unit: m}
  d0: {value: 0.1, unit: m}
  a1: {value: 0.6, unit: m}
  l1: {value: 0.3, unit: m}
  r:  {value: 0.01, unit: m, description: bar radius}
  b1: {value: 0.1, unit: N*m*s/rad}
  b2: {value: 0.002, unit: N*m*s/rad}
  fc1: {value: 0.05, unit: N*m}
  fc2: {value: 0.003, unit: N*m}
  tau01: {value: 0.02, unit: N*m}
  tau02: {value: 0.003, unit: N*m}
  I_hub: {value: 0.004, unit: kg*m^2, description: motor hub about the motor axis}
  cy: {value: 0.01, unit: m}
  cz: {value: -0.008, unit: m}
  Pxy: {value: 2e-4, unit: kg*m^2}
  Pxz: {value: -5e-4, unit: kg*m^2}
  Pyz: {value: 4e-4, unit: kg*m^2}
  I1: {value: "m1*(2*a0)^2/12 + m1*r^2/4 + I_hub", unit: kg*m^2}
  I2: {value: "m2*a1^2/12 + m2*r^2/4", unit: kg*m^2}
dh:
  - name: theta1
    type: revolute
    actuated: true
    a: a0
    alpha: -90deg
    friction: {viscous: b1, coulomb: fc1, smoothing: 0.5, offset: tau01}
    link: {mass: m1, com: [-a0, 0, 0], inertia: {xx: "m1*r^2/2 + I_hub", yy: I1, zz: I1}}
  - name: pivot
    type: fixed
    a: d0
    alpha: -90deg
    theta: -90deg
  - name: theta2
    type: revolute
    a: a1
    friction: {viscous: b2, coulomb: fc2, smoothing: 0.5, offset: tau02}
    link:
      mass: m2
      com: ["l1 - a1", cy, cz]
      inertia: {xx: "m2*r^2/2 + 0.002", yy: I2, zz: I2, xy: Pxy, xz: Pxz, yz: Pyz}
sensors:
  - {joint: theta1, counts_per_rev: 512}
  - {joint: theta2, counts_per_rev: 512}
actuator:
  joint: theta1
  torque_limit: tau_max
