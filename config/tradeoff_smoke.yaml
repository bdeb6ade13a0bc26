# The trade-off sweep on the smoke cell, for tests (tests/test_tradeoff.py) and a quick look:
#   snakemake --cores 2 tradeoff --configfile config/smoke.yaml --config tradeoff_config=config/tradeoff_smoke.yaml
# Same DAG as config/tradeoff.yaml, a few points: the smoke cell (config/smoke.yaml, ~410
# disks, a revolution in 6.3 s) sheared for one revolution.
name: smoke cell

integrators: [verlet, gear, euler]
tc_over_dt: [15, 30, 100]
converged: {integrator: verlet, tc_over_dt: 100}
baseline: {integrator: verlet, tc_over_dt: 30}
skin: [0.2]
near_skin: [1.0]

collision:
  table2: {gamma_n: 0.19}
gas: {n: 40, speed: 0.05, R: 0.04, duration: 0.3, seeds: [1, 2]}

cell:
  from: reference
  set: {}
  shear_revolutions: 1
  snapshots: {start: 3.14, interval: 0.1, count: 32}
  contacts: true
  window: {start: 3.14, end: null, spacing: 0.1}
  seeds: [1, 2, 3]
  keep_runs: false

norms:
  vt_log: [0.5, 3.0]
  spin: [0.0, 4.0]
  phi: [0.0, 6.0]
