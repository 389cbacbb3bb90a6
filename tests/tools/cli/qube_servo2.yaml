# Quanser QUBE-Servo 2 rotary pendulum, a small rig whose inertias are ~1e-4 kg m^2: arm and
# pendulum of the QUBE-Servo 2 user manual (rotary arm 0.095 kg, 0.085 m; pendulum 0.024 kg,
# 0.129 m; uniform rods pivoted at one end), 2048-count encoders; viscous coefficients of
# Quanser's rotary pendulum model (Dr 0.0015, Dp 0.0005 N m s/rad); torque limit
# kt * 10 V / Rm = 0.042 * 10 / 8.4 = 0.05 N m.
name: qube_servo2
convention: standard
gravity: g
parameters:
  g:  {value: 9.81}
  tau_max: {value: 0.05}
  mr: {value: 0.095}
  mp: {value: 0.024}
  Lr: {value: 0.085}
  Lp: {value: 0.129}
  Dr: {value: 0.0015}
  Dp: {value: 0.0005}
  Jr: {value: "mr*Lr^2/12"}
  Jp: {value: "mp*Lp^2/12"}
dh:
  - name: theta1
    type: revolute
    actuated: true
    a: Lr
    alpha: -90deg
    friction: Dr
    link: {mass: mr, com: ["-Lr/2", 0, 0], inertia: {xx: 0, yy: Jr, zz: Jr}}
  - name: pivot
    type: fixed
    a: 0
    alpha: -90deg
    theta: -90deg
  - name: theta2
    type: revolute
    a: Lp
    friction: Dp
    link: {mass: mp, com: ["Lp/2", 0, 0], inertia: {xx: 0, yy: Jp, zz: Jp}}
sensors:
  - {joint: theta1, counts_per_rev: 2048}
  - {joint: theta2, counts_per_rev: 2048}
actuator:
  joint: theta1
  torque_limit: tau_max
