# Claim 15, decided: is the slowing of the shear zone over revolutions 2-6 (docs/fails.md,
# steady_reference_shear_zone) a transient that ends, or does it go on? The reference run
# sheared for 12 revolutions, 2 seeds, without contacts (the kinematics only), with vt_block
# one block per revolution after the first (11). Only its study is made:
#   snakemake --cores 2 results/studies/steady_long.nc --configfile config/paper.yaml config/readings/steady_long.yaml
#   /usr/bin/python3 -m paper_checks.revolutions results/studies/steady_long.nc
# The other studies' reductions change with steady_blocks: run it in a folder of its own.
schedules:
  xlong: {shear_revolutions: 12, snapshots: {start: 62.8, interval: 0.2, count: 3456}, contacts: false}
studies:
  steady_long:
    figures: []
    description: "the reference run (mu_bottom = 2e-5) sheared 12 revolutions: does the shear zone's slowing end?"
    from: reference
    schedule: xlong
    seeds: 2
reduce:
  steady_blocks: 11
