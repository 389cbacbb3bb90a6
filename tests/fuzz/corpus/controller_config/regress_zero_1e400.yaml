encoders: {zero_angles: [1e400, 180deg]}
