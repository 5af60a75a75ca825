# Default command-line options of this workflow (Snakemake reads profiles/default/ by itself).
# After an interrupted run (Ctrl-C, kill -INT or -TERM) the outputs of the jobs that were
# running are marked incomplete; a plain rerun re-makes them instead of stopping with
# IncompleteFilesException. (A run killed with -KILL also leaves its lock: `snakemake --unlock`.)
rerun-incomplete: true
# Jobs are chosen greedily, not by Snakemake's default ILP: the ILP runs the CBC solver in a
# subprocess at every scheduling step (tens of milliseconds each, for a DAG of ~60 jobs whose
# order hardly matters on two cores), and a SIGTERM that arrives while CBC runs could leave
# Snakemake waiting forever on its zombie (seen once in the interrupt test of the tests).
scheduler: greedy
