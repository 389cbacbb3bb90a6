sample_period: 1e-324
