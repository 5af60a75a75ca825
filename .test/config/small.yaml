# The small configuration of the workflow tests (tests/sandbox.py): the two cases of Figure 6
# (figures.centrode_energies) with short trajectories, and a sweep of 5 energies, so that every
# rule runs in about half a minute.
energies: [90, 150]
solver: {trajectory_points: 201}
sweep: {points: 5}
