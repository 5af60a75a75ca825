# A case whose shooting cannot converge (tests/test_failures.py): with m0 = 0.2 kg and k = 0.4
# kg/s the points are used up at m0/k = 0.5 s, while the extremal of E0 = 10 J would need
# t_f ~ 0.8 s; 90 and 150 J take 0.38 s and 0.28 s and are solved. Other physics than the
# paper's, so a run of its own. The sweep starts at 60 J: below 1.91 J even the fastest possible
# arrival outlasts the mass, which the validation refuses before any job.
run: failing
params: {m0: 0.2, k: 0.4}
energies: [10, 90, 150]
solver: {trajectory_points: 201}
sweep: {low: 60.0, points: 5}
