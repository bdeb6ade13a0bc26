# Claim 15, the rest of it: Table II's 2911 disks (below jamming) do not reach a steady state
# within 12 revolutions (steady_long.yaml). Does a jammed packing? The reference run sheared for
# 12 revolutions at phi = 0.824 (2957 disks, at jamming) and 0.834 (2993 disks, above it),
# 3 seeds each, without contacts, one v_t block per revolution after the first (11).
#   snakemake --cores 2 results/studies/steady_long_0824.nc results/studies/steady_long_0834.nc --configfile config/paper.yaml config/readings/steady_long_jammed.yaml
#   /usr/bin/python3 -m paper_checks.revolutions results/studies/steady_long_0824.nc --observables
# The other studies' reductions change with steady_blocks: run it in a folder of its own.
schedules:
  xlong: {shear_revolutions: 12, snapshots: {start: 62.8, interval: 0.2, count: 3456}, contacts: false}
studies:
  steady_long_0824:
    figures: []
    description: "the reference run at phi = 0.824 (at jamming) sheared 12 revolutions: is a jammed packing steady?"
    from: reference
    schedule: xlong
    seeds: 3
    set: {fill.phi: 0.824}
  steady_long_0834:
    figures: []
    description: "the reference run at phi = 0.834 (above jamming) sheared 12 revolutions: is a jammed packing steady?"
    from: reference
    schedule: xlong
    seeds: 3
    set: {fill.phi: 0.834}
reduce:
  steady_blocks: 11
