safety: {dead_band_counts: 1e10}
