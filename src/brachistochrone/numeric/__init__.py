"""The numeric layer: the generated code of a derivation, loaded for scalar and vector use, and
the compiled backward integrator (no sympy: loading a model is cheap)."""
