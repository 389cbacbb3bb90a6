estimator: &e {sensor_noise: 0.001}
switch: *e
