# SLURM profile: snakemake --profile workflow/profiles/slurm all   (docs/slurm.md)
# Each job is submitted by submit.py as `sbatch --parsable` with its rule's threads
# (--cpus-per-task), mem_mb (--mem) and runtime (--time, minutes), and polled by status.py on
# `scontrol show job` (sacct only as a fallback): this works on a bare slurmctld + slurmd with
# accounting_storage/none. Snakemake 7.21's native --slurm executor polls sacct and so needs
# slurmdbd; where a cluster has it, `snakemake --slurm --default-resources slurm_partition=P
# slurm_account=A ...` works too (same resource names as below).
cluster: >-
  workflow/profiles/slurm/submit.py
  --rule {rule} --threads {threads} --mem-mb {resources.mem_mb} --runtime {resources.runtime}
  --partition '{resources.slurm_partition}' --account '{resources.slurm_account}'
cluster-status: workflow/profiles/slurm/status.py
cluster-cancel: scancel
# a job lost to the cluster (cancelled, preempted, node failure) is submitted once more
restart-times: 1
jobs: 50
max-jobs-per-second: 5
max-status-checks-per-second: 2
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
# The settings of this cluster: partition and account of every job (empty: the cluster's
# default); per rule: --set-resources simulate:slurm_partition=long
default-resources:
  - mem_mb=1000
  - runtime=60
  - slurm_partition=""
  - slurm_account=""
