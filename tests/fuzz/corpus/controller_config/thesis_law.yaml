# The thesis's swing-up law (the torque law on the total energy, thesis §2.4).
swing_up: {law: thesis}
