"""The solver layer: shooting map, damped Newton, the cold start by continuation in E0, the
diagnosis of where a family of extremals ends, the critical energy (by Newton on min_t F_N
|v_b|, and as one root of the augmented system), maps of it and of t_f over grids of the
parameters, its curve along one parameter, and the energy sweep. Numpy and the numeric layer
only (no sympy; scipy only where a method needs it: the reference backend and the limit of
impulsive controls)."""
