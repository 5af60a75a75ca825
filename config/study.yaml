# Parameter study of the mass rate k: 12 energies x 8 mass rates = 96 independent solve jobs.
# Overrides config/config.yaml (only this section):
#   snakemake study --configfile config/study.yaml -j2                                 # locally
#   snakemake study --configfile config/study.yaml --workflow-profile workflow/profiles/slurm
# Output: results/study/summary.csv (k, E0, t_f, p(t_f), residuals) and one folder per job.
study:
  energies: [5, 10, 20, 30, 45, 60, 75, 90, 120, 150, 180, 201]  # [J], eq. (12)
  k: [0.0, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0]                     # [kg/s], eq. (1); 0: constant mass
