# The small configuration of the workflow tests (tests/pipeline.py): the two cases of Figure 6
# (figures.centrode_energies) with short trajectories, so every rule runs in about a minute.
energies: [90, 150]
solver: {trajectory_points: 201}
