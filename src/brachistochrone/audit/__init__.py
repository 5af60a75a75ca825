"""The audit of the paper: Table 1 against the printed one, the textual claims, transversality
at t0, the other model variant, and the independent direct method."""
