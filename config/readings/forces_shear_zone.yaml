# Reading of Fig. 21: p(f/<f>) of the disk-disk contacts of disks in the shear zone r < 6.6
# only (the paper: "average over all disks", the default).
reduce: {force_r_range: [0.0, 6.6]}
