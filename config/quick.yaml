# The quick setting (README, "Verdicts against cost"): the whole paper at the fast preset, the
# cheapest t_c/dt inside the seed noise (docs/accuracy.md), at a fifth of the paper preset's CPU
# time. Measured at half the default seeds it judged every claim as the paper preset did (15 of
# 15; 57 of 60 checks, docs/data/paper_vs_fast.md). Not for table2_time_step, the check of
# Table II's t_c/dt itself, which this setting changes by construction.
#   snakemake --cores all all --configfile config/paper.yaml config/quick.yaml
preset: fast
