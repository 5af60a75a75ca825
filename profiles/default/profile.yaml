# Default command-line options of this workflow (Snakemake reads profiles/default/ by itself).
# After an interrupted run (Ctrl-C, kill -INT or -TERM) the outputs of the jobs that were
# running are marked incomplete; a plain rerun re-makes them instead of stopping with
# IncompleteFilesException. (A run killed with -KILL also leaves its lock: `snakemake --unlock`.)
rerun-incomplete: true
