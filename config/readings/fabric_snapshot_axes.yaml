# Reading of Fig. 20: histogram the major axis of each snapshot's per-disk fabric tensor over
# all 1500 snapshots, instead of the axis of each disk's time-averaged tensor (the paper's
# text, the default). Only the reduction changes (no new simulation).
#   snakemake --cores 2 checks --configfile config/paper.yaml config/readings/fabric_snapshot_axes.yaml
reduce: {fabric_reading: snapshot_axes}
