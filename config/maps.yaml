# A map of 10^4 points for a cluster: the critical energy of both models over k x R, 101 x 101
# points (step 0.01 in each, the paper's point k = 0.4 kg/s, R = 0.5 m among them), in chunks
# of 500 points: 21 jobs per model, each solving its points by continuation. Adds the map
# critical_energy_fine to the default maps (only the maps section is overridden):
#   snakemake maps --configfile config/maps.yaml -j2                                  # locally
#   snakemake maps --configfile config/maps.yaml --workflow-profile workflow/profiles/slurm
# Output: results/maps/critical_energy_fine.csv (model,k,R,E0c,success,reason,t_star) and
# paper_figures/maps/critical_energy_fine.{pdf,png}; one chunk per job in
# results/maps/critical_energy_fine/<model>/chunk_<i>.csv.
maps:
  chunk_points: 500
  grids:
    critical_energy_fine:
      quantity: E0c
      models: [as_printed, consistent]
      energies: []
      axes:
        k: {low: 0.0, high: 1.0, points: 101}
        R: {low: 0.1, high: 1.1, points: 101}
