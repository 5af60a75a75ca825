# Another mass rate than the paper's, as a run of its own (tests/test_integrity.py: a run with
# other physics leaves every byte of the paper's run unchanged).
run: k0.2
params: {k: 0.2}
energies: [90]
figures: {centrode_energies: [90]}
solver: {trajectory_points: 201}
sweep: {points: 3}
