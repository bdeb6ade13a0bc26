# The jamming scan narrowed to its transition at the paper's friction: mu = 0.44 only, geometric
# phi 0.815 to 0.835 (the full grid, 0.800 to 0.840 at mu = 0.44 and 0, is the default of
# readings.jamming; docs/jammed.md). Every phi below 0.815 lies below the transition (the at-rest
# jamming point is near 0.810, and a sheared packing needs more), so the window decides the rule
# as the full grid would unless a point below it passed in every seed; the full grid is the check
# of that. About 9 x 3 runs of ~430 s on one core of a 2.0 GHz Skylake-SP.
#   snakemake --cores all jamming --configfile config/paper.yaml config/jamming_window.yaml
readings:
  jamming:
    phi: [0.815, 0.8175, 0.82, 0.8225, 0.825, 0.8275, 0.83, 0.8325, 0.835]
    mu: [0.44]
