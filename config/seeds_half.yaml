# Half the default seeds (docs/statistics.md §5): 4 per 2-revolution point, 3 for the
# 6-revolution reference and reversed runs; 83 simulations instead of 166, at about twice the
# claims two runs judge differently (1.6 against 0.74 expected):
#   snakemake --cores all figures --configfile config/paper.yaml config/seeds_half.yaml
seeds: 4
studies:
  reference:
    seeds: 3
  reversed:
    seeds: 3
