# Reading: the paper's phi values as geometric area fractions (disk area over the annulus
# between the rings) instead of proportional to the disk count (2911 <-> 0.811). Only the phi
# study (Figs. 15-16) changes; Table II's 2911 disks are geometric phi = 0.8038.
#   snakemake --cores 2 checks --configfile config/paper.yaml config/readings/phi_geometric.yaml
studies:
  phi:
    set: {fill.phi_definition: geometric}
