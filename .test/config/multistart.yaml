# The multistart of the target `direct` kept small (tests/test_multistart.py), on top of
# small.yaml: two starts per model and case, one per job, so that the two cases of small.yaml
# make eight multistart jobs of a few seconds each.
direct: {multistart: {seed: 27, starts: 2, chunk: 1, max_iter: 300}}
