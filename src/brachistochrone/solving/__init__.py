"""The solver layer: shooting map, damped Newton, continuation in E0, the critical energy and
the energy sweep. Numpy and the numeric layer only (no sympy; scipy only where a method needs
it: the reference backend, and the one-dimensional searches of the critical energy)."""
