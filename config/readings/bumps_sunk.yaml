# Reading: wall bumps mostly sunk into the ring (centres 0.5 mm inside the ring radius, so a
# quarter of each 1 mm bump's diameter stands in the gap). The paper's Fig. 2b does not say where
# the bump centres sit; the default (paper.yaml) puts them on the ring (half of each bump in the gap).
#   snakemake --cores 2 checks --configfile config/paper.yaml config/readings/bumps_sunk.yaml
# Outcome (docs/readings.md).
kernel:
  walls:
    inner: {bump_offset: -0.0005}
    outer: {bump_offset: -0.0005}
