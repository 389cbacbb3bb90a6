safety: {max_speed: 1e400}
