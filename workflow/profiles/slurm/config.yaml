# Snakemake workflow profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in
# requirements/slurm.txt). Every job becomes one sbatch job, but the local rules (derive, and
# the jobs that only gather: study_summary, map_table, map_figure, map_curve_figure), which run
# where Snakemake runs; the working directory must be on a file system that the compute nodes
# share (the venv too: jobs run its snakemake and python).
#
#   snakemake study --configfile config/study.yaml --workflow-profile workflow/profiles/slurm
#
# Site settings go on the command line or in a copy of this file, for example
#   --default-resources slurm_partition=short slurm_account=myproject
# (without an account, the plugin asks sacctmgr; --slurm-no-account skips that where the
# cluster keeps no accounts, as the single-node test cluster of .ci/slurm.sh does).
executor: slurm
jobs: 100                # jobs queued at once
latency-wait: 30         # seconds to wait for outputs to appear on the shared file system
retries: 1               # a node failure should not fail the study
printshellcmds: true
default-resources:
  runtime: 10            # minutes; a solve takes well under a second, startup included
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  derive:
    runtime: 20          # the symbolic derivation (sympy) and the C compile: ~10 s
