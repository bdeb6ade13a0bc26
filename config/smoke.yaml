# Smoke profile: the paper's DAG (every study, every figure) on a small, fast cell, for CI.
#   snakemake --cores 2 --configfile config/smoke.yaml figures
# Merged over config/paper.yaml (nested keys replace single values; lists are replaced whole).
# A cell of R_in = 5 cm, R_out = 10 cm holds ~410 disks at the paper's phi; omega = 1 s-1
# makes a revolution 6.3 s, and the runs are 1.5 (short) and 3 (long) revolutions.
profile: smoke

kernel:
  walls:
    inner: {radius: 0.05, omega: 1.0}
    outer: {radius: 0.10}
  protocol: {compression_rate: 0.05, relax_time: 0.2}
  output: {progress_interval: 2}

schedules:
  short: {shear_revolutions: 1.5, snapshots: {start: 6.28, interval: 0.1, count: 30}, contacts: false}
  long: {shear_revolutions: 3, snapshots: {start: 6.28, interval: 0.05, count: 240}, contacts: true}

# one seed, and two where a multi-point and a single-run study exercise the seed machinery
seeds: 1
studies:
  mu:
    seeds: 2
  reference:
    seeds: 2
  reversed:
    seeds: 1
  outer:
    set: {walls.outer.omega: 1.0}
  reversed:
    set: {walls.inner.omega: -1.0}

reduce:
  kinematics: {start: 6.28, end: 9.28, spacing: 0.1}
  fabric: {start: 6.28, end: null, spacing: 0.1}
  forces: {start: 6.28, end: 9.28, spacing: 0.05}
  steady: {start: 6.28, end: null, spacing: 0.1}
  far_field: {start: 6.28, end: null, spacing: 0.1}
  steady_blocks: 3
  error_blocks: 5
  profile_positions: 25
  pdf_r: [1, 2, 4]
  fabric_rings: [[0, 2.2], [2.2, 4.4], [4.4, 6.8]]
  stress_snapshot: 6.28

resources:
  simulate_runtime_min: {short: 5, long: 10}

# a short movie: 60 of the 240 snapshots, small frames
movies: {every: 4, size: 480, runtime_min: 10}

# the jamming scan on the small cell: two packing fractions, two seeds, 1.5 revolutions
readings:
  jamming:
    phi: [0.80, 0.83]
    seeds: 2
    shear: {revolutions: 1.5, snapshots: {start: 6.28, interval: 0.5, count: 6}}
    criterion: {r_min: 3.0}
  preparations:
    seeds: 1
