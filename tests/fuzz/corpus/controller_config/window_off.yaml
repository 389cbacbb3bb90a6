# The thesis rig's safety: the motor goes off when the pendulum leaves the balance window;
# double precision, to build the exported controller in both scalars.
scalar: double
safety: {on_leaving_window: off}
