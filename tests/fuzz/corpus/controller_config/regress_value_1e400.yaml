sample_period: 1e400
