safety: {dead_band_counts: 1073741825}
