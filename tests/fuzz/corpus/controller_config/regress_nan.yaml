sample_period: .nan
