# The speed/accuracy trade of the kernel's numerics (docs/accuracy.md):
#   snakemake --cores all tradeoff
#   snakemake --cores all tradeoff --configfile config/smoke.yaml --config tradeoff_config=config/tradeoff_smoke.yaml
# Results: results/tradeoff/tradeoff.{json,md}, the figure results/tradeoff/tradeoff.{png,pdf}.
#
# The reference cell is the workflow config's (config/paper.yaml, or smoke.yaml with
# --configfile) named run `cell.from`, with `cell.set` on top; every point of the sweep is that
# run at one numerical setting, sheared for `cell.shear_revolutions` (shorter than the paper's
# 6: one revolution, averaged over its second half, so that the whole sweep fits in about an
# hour of one core) and reduced with the workflow's `reduce` settings, its windows replaced by
# `cell.window`. Every error is measured against the converged setting at the same seed; the
# noise floor is the same measure between converged runs of different seeds.
name: paper cell

integrators: [verlet, gear, euler]
tc_over_dt: [10, 15, 20, 30, 40, 60, 100, 200]
converged: {integrator: verlet, tc_over_dt: 200}
# Where the neighbour-list settings are varied (the paper's setting); skin in units of
# species[0].diameter (default 0.1), near_skin as a fraction of skin (default 1/40).
baseline: {integrator: verlet, tc_over_dt: 60}
skin: [0.05, 0.2, 0.4]
near_skin: [0.00625, 0.1, 1.0]

# (a) Head-on collisions of two small disks, each case a set of contact keys (8 contact phases
# per run); and an elastic, frictionless gas (gamma_n = 0) in a smooth ring.
collision:
  table2: {gamma_n: 0.19}
  e_n_0.01: {gamma_n: null, e_n: 0.01}
  e_n_0.99: {gamma_n: null, e_n: 0.99}
gas: {n: 100, speed: 0.05, R: 0.06, duration: 2.0, seeds: [1, 2, 3, 4]}

# (b) The reference cell.
cell:
  from: reference                 # mu_bottom = 2e-5 (Fig. 9 on)
  set: {}
  shear_revolutions: 1
  snapshots: {start: 31.4, interval: 0.2, count: 158}
  contacts: true
  window: {start: 31.4, end: null, spacing: 0.2}
  seeds: [1, 2, 3, 4, 5]          # the first serves every point; all at `converged`: the noise floor
  keep_runs: false                # delete each run.h5 once reduced (34 MB each)

# The norms of a profile's difference from the converged run's (docs/accuracy.md).
norms:
  vt_log: [0.5, 4.0]              # RMS of log10 v_t over the shear zone (r in d_small)
  spin: [0.0, 6.0]                # RMS of s where it oscillates
  phi: [0.0, 20.0]                # RMS of phi(r) over the gap
