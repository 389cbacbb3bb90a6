swing_up: {gain: 1e400, acceleration_limit: 1e300}
