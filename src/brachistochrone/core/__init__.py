"""The base layer every job imports: parameters, case keys, state layout, tolerances, artifacts.

Numpy and the standard library only (no sympy, scipy or matplotlib), so importing it is cheap.
"""
