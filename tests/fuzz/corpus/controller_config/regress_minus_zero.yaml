estimator: {sensor_noise: -0}
