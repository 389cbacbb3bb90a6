lqr: {q_diag: [1e400, 0, 1, 0], r: 1}
