# Reading: wall bumps fully proud of the ring (centres one bump radius outside the ring, each
# bump tangent to it, all of it in the gap). See bumps_sunk.yaml.
#   snakemake --cores 2 checks --configfile config/paper.yaml config/readings/bumps_proud.yaml
kernel:
  walls:
    inner: {bump_offset: 0.001}
    outer: {bump_offset: 0.001}
