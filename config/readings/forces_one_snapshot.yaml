# Reading of Fig. 21: one snapshot instead of the 600 of one revolution.
reduce:
  forces: {start: 62.8, end: 62.9, spacing: 0.1}
