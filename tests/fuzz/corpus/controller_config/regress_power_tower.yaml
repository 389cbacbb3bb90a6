sample_period: ((10^1000)^1000)^1000
