"""The symbolic layer, the only place sympy is imported: the model, the automated derivation of
the singular-arc TPBVP, the code generated from it and its document."""
