# Local profile: snakemake --profile workflow/profiles/default figures
# (Snakemake 7.21 does not load workflow/profiles/default by itself; name it, or export
#  SNAKEMAKE_PROFILE=workflow/profiles/default.)
cores: 2
printshellcmds: true
rerun-incomplete: true
keep-going: false
latency-wait: 5
show-failed-logs: true
default-resources:
  - mem_mb=1000
  - runtime=60
resources:
  - mem_mb=16000
