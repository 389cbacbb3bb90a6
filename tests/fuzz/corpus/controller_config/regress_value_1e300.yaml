sample_period: 1e300
lqr: {r: 1e300}
safety: {max_speed: 1e300}
