"""The critical energy, where min_t F_N first reaches zero: its search in E0 (:mod:`.energy`),
the critical point as one root of the augmented system (:mod:`.point`, with the numerator of
F_N and its derivatives, :mod:`.numerator`), and the critical energy continued along one
parameter (:mod:`.curve`) with its turns and jumps located (:mod:`.events`)."""
