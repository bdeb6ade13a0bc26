# The jammed reading (docs/jammed.md): every study of the paper with the reference cell that the
# rule of docs/jammed.md, fixed before any check was looked at, calibrates from the jamming scan:
# the smallest disk count from which every seed stays load-bearing through revolution 2 outside
# the shear zone, 2988 disks (2577 + 411; geometric phi 0.8251, scan grid point
# 0.825, mu = 0.44, 3 seeds: docs/data/jamming.json). Every phi of the paper's
# study maps by the rule the text uses for 0.811 (N proportional to phi): its label stays, the
# kernel gets phi * N_J / 2911. Nothing else changes: Table II, walls, protocol, schedules, seeds,
# reductions, checks and their bounds.
# Generated: python3 -m workflow.lib.jammed_overlay docs/data/jamming.json config/paper.yaml
# Run it in a checkout of its own (its results/ tree is the jammed reading's):
#   snakemake --cores all all --configfile config/paper.yaml config/readings/jammed.yaml
kernel:
  fill:
    phi: 0.8324360010040506
    phi_definition: paper
studies:
  phi:
    parameter:
      cases:
      - value: 0.784
        set:
          fill.phi: 0.8047223486894891
      - value: 0.793
        set:
          fill.phi: 0.8139602327943429
      - value: 0.811
        set:
          fill.phi: 0.8324360010040506
      - value: 0.824
        set:
          fill.phi: 0.8457796113777283
      - value: 0.834
        set:
          fill.phi: 0.856043927049788
