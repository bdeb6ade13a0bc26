# config/tradeoff.yaml cut to what fitted one core of a machine shared by many (load 8-13 on
# 2 cores: the sweep got a quarter of a core) within about an hour (docs/accuracy.md):
#   snakemake --cores 1 tradeoff --config tradeoff_config=config/tradeoff_short.yaml
# The same collisions, gas and norms; of the reference cell, less the points that cost most and
# add least:
# - the converged reference is Verlet at t_c/dt = 100, not 200 (three seeds at 200 were 40% of
#   the whole sweep): 200 runs at the first seed only, as a point measured against it; the
#   head-on collision and the gas still measure 200 for every integrator;
# - gear at 40 and above, euler at 40 and above, and euler at 15 (the cheap end of each curve
#   stays: where the preset `fast` is decided);
# - the converged runs of seeds 4 and 5 (3 seeds, 3 pairs, for the noise floor);
# - five of the six neighbour-list variants (near_skin 1.0, no near list, stays).
name: paper cell (short)

integrators: [verlet, gear, euler]
tc_over_dt: [10, 15, 20, 30, 40, 60, 100, 200]
converged: {integrator: verlet, tc_over_dt: 100}
baseline: {integrator: verlet, tc_over_dt: 60}
skin: [0.05, 0.2, 0.4]
near_skin: [0.00625, 0.1, 1.0]
skip: [gear-40-seed1, gear-60-seed1, gear-100-seed1, gear-200-seed1,
       euler-15-seed1, euler-40-seed1, euler-60-seed1, euler-100-seed1, euler-200-seed1,
       verlet-100-seed4, verlet-100-seed5,
       verlet-60-seed1-skin0.05, verlet-60-seed1-skin0.2, verlet-60-seed1-skin0.4,
       verlet-60-seed1-near0.00625, verlet-60-seed1-near0.1]

collision:
  table2: {gamma_n: 0.19}
  e_n_0.01: {gamma_n: null, e_n: 0.01}
  e_n_0.99: {gamma_n: null, e_n: 0.99}
gas: {n: 100, speed: 0.05, R: 0.06, duration: 2.0, seeds: [1, 2, 3, 4]}

cell:
  from: reference
  set: {}
  shear_revolutions: 1
  snapshots: {start: 31.4, interval: 0.2, count: 158}
  contacts: true
  window: {start: 31.4, end: null, spacing: 0.2}
  seeds: [1, 2, 3, 4, 5]
  keep_runs: false

norms:
  vt_log: [0.5, 4.0]
  spin: [0.0, 6.0]
  phi: [0.0, 20.0]
