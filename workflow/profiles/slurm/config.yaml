# SLURM profile: snakemake --profile workflow/profiles/slurm all
# Uses the generic --cluster interface with sbatch and a status script rather than Snakemake
# 7.21's native --slurm executor, because that one polls `sacct` and so needs slurmdbd
# (accounting), which many small clusters do not run. status.py asks scontrol first.
cluster: >-
  mkdir -p logs/slurm &&
  sbatch --parsable
  --job-name=shearcell-{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=logs/slurm/{rule}-%j.out
cluster-status: workflow/profiles/slurm/status.py
cluster-cancel: scancel
jobs: 50
max-jobs-per-second: 5
max-status-checks-per-second: 2
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  - mem_mb=1000
  - runtime=60
