# Reading: the compression protocol. The paper only says the outer ring is moved in until it
# reaches R_out; its speed is ours (0.01 m/s, the wheel's speed). A ring moving in at
# 0.003 m/s lets the packing settle onto the wheel (more contacts, no more pressure: see the
# jamming scan, `snakemake --cores 2 jamming`).
#   snakemake --cores 2 checks --configfile config/paper.yaml config/readings/compression_slow.yaml
kernel:
  protocol: {compression_rate: 0.003}
