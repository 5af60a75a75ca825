"""Placeholder of the defaults module (the settings branch brings the full one)."""

DEFAULTS = {
    "run": "paper",
    "model": "as_printed",
    "params": {"M": 20.0, "m0": 10.0, "k": 0.4, "v_r": 10.0, "R": 0.5, "g": 9.80665, "a": 1.0},
    "boundary": {"q1_final_over_a": 0.7, "q2_final": 0.0, "q3_final_over_pi": 0.5},
}
