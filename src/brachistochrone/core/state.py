"""Names of the state variables, in the order the generated code and the stored tables use.

``REDUCED`` is the state of the reduced singular-arc TPBVP (nine unknowns, see
:mod:`brachistochrone.symbolic.derivation`); ``FULL`` the 14-dimensional canonical state
(state and costate of eq. 20).
"""

REDUCED = ("q1", "q2", "q3", "q4", "p1", "p2", "p3", "lambda3", "v3")
FULL = ("q1", "q2", "q3", "q4", "p1", "p2", "p3")
FULL += ("lambda1", "lambda2", "lambda3", "lambda4", "v1", "v2", "v3")
