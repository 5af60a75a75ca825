"""The default of every configuration key, in one place: the paper's configuration.

:data:`DEFAULTS` mirrors the workflow's configuration key by key (every key of every section).
``Params``, ``GridSettings`` and the defaults of the solver's keyword arguments read it;
``config/config.yaml`` and ``config/README.md`` are generated from it and from the schema
(``python -m brachistochrone.settings.docs --write``), and the schema
(``workflow/schemas/config.schema.yaml``) carries the types, bounds and descriptions but no
defaults; what the paper's parameters mean is written in ``config/systems/paper.yaml`` only.
``tests/test_defaults.py`` checks that the three have the same keys and that the committed
files are what the generator writes.

The values are typed as the YAML file writes them (``20.0`` a float, ``2001`` an int), since
the artifacts embed them: an int where a float was would change their bytes.
"""

from __future__ import annotations

from .meanings import models as _paper_models

#: The paper's models (config/systems/paper.yaml's derived equations and declared variant),
#: the maps' and curves' of both; the curves of the printed model name it alone.
_MODELS = _paper_models()

DEFAULTS = {
    # The paper's configuration is the run "paper" (results/, paper_figures/).
    "run": "paper",
    # The paper's system (section 1, eqs. 1-4, 13, 40), described in a file of its own.
    "system": "config/systems/paper.yaml",
    # Eq. (18) exactly as printed: Table 1 was computed with it.
    "model": "as_printed",
    # The paper's parameters, eq. (40), and final position, eq. (13): what each means, its unit
    # and its sign are written in config/systems/paper.yaml (brachistochrone.core.meanings).
    "params": {"M": 20.0, "m0": 10.0, "k": 0.4, "v_r": 10.0, "R": 0.5, "g": 9.80665, "a": 1.0},
    # q(t_f) = (0.7 a, 0, pi/2); the initial position is q = 0, eq. (12).
    "boundary": {"q1_final_over_a": 0.7, "q2_final": 0.0, "q3_final_over_pi": 0.5},
    # Initial energies E0 [J] of eq. (12): the rows of Table 1, and the critical energy.
    "energies": [10, 30, 60, 90, 150, 201, "critical"],
    "solver": {
        # DOP853 tolerances of the backward integration: at 1e-12 the error in t_f is ~1e-11,
        # two orders below the 1e-9 s stability the replication promises.
        "rtol": 1.0e-12,
        "atol": 1.0e-12,
        "trajectory_points": 2001,  # samples of each stored trajectory, uniform in t
        "backend": "auto",  # native where a C compiler works, else scipy
    },
    # Critical energy (min_t F_N = 0, the end of Table 1): safeguarded Newton upward.
    "critical": {
        "search_start": 100.0,  # [J], eq. (12); min_t F_N > 0 there (Table 1)
        "growth": 1.05,  # upward step where Newton points the wrong way [-]
    },
    # Sampling of the tables behind Figures 2-6 and the Kelley check, eq. (39).
    "analysis": {
        "grid_points": 2001,  # uniform base grid on [0, t_f]
        "max_turn_deg": 1.0,  # [deg], tangent of the fixed centrode, eq. (42)
        "max_reaction_step": 0.005,  # F_T, F_N of eq. (44), fraction of max |u|
        "max_log_mu_step": 0.02,  # [decades] of |F_T|/F_N, eq. (44)
        "mu_floor": 0.01,  # bottom of Figure 4
        "max_rounds": 40,  # bisection rounds
    },
    "figures": {
        "centrode_energies": [90, 150],  # [J], the panels of Figure 6
    },
    # Parameter study (target `study`): a small grid; config/study.yaml is the cluster one.
    "study": {
        "energies": [60, 150],  # [J], eq. (12)
        "k": [0.2, 0.4],  # [kg/s], eq. (1)
    },
    # Energy sweep up to the critical energy, by continuation.
    "sweep": {
        "low": 1.0,  # [J], eq. (12)
        "points": 100,  # grid points, both ends included
    },
    # The direct method (target `direct`): its multistart, the evidence that the extremal is the
    # minimum (audit.multistart): 12 random starts per model and case, 4 per job.
    "direct": {
        "multistart": {
            "seed": 27,  # issue 27
            "starts": 12,
            "chunk": 4,  # three jobs per model and case
            "max_iter": 500,  # a solved start takes 20-400 iterations
        },
        # The printed model's t_f under bounded controls (issue 27): U = 1000 N, which Table 1's
        # extremals stay within (771 N at most), and two larger bounds towards the impulsive
        # limit; at 10 J, 90 J and the computed critical energy.
        "bounded_control": {
            "bounds": [1000.0, 2000.0, 5000.0],  # [N], and N m for u3
            "energies": [10, 90, "critical"],
        },
    },
    # Maps over the design parameters (target `maps`): the critical energy over k x R, 441
    # points with the paper's (k = 0.4 kg/s, R = 0.5 m), for both models, and its curves along
    # one parameter; config/maps.yaml adds a map of 10^4 points for a cluster.
    "maps": {
        "chunk_points": 221,  # two chunks per model: four jobs for two cores
        "grids": {
            "critical_energy": {
                "quantity": "E0c",
                "models": list(_MODELS),
                "energies": [],
                "axes": {
                    "k": {"low": 0.0, "high": 1.0, "points": 21},  # [kg/s], step 0.05
                    "R": {"low": 0.1, "high": 1.1, "points": 21},  # [m], step 0.05
                },
            },
        },
        # E0c along one parameter: the map's row R = 0.5 and column k = 0.4 (the consistent
        # model's curve turns at R ~ 0.155 m), and two curves with events of the printed model.
        "curves": {
            "critical_energy_k": {
                "models": list(_MODELS),
                "parameter": "k",
                "start": 0.0,
                "stop": 1.0,
            },
            "critical_energy_R": {
                "models": list(_MODELS),
                "parameter": "R",
                "start": 1.1,
                "stop": 0.1,
            },
            "minimum_jumps": {  # the lowest minimum of F_N jumps to another time near 2.453
                "models": ["as_printed"],
                "parameter": "q3_final_over_pi",
                "start": 2.0,
                "stop": 2.5,
            },
            "minimum_at_arrival": {  # the minimum of F_N reaches t_f near q2_final = -0.729 m
                "models": ["as_printed"],
                "parameter": "q2_final",
                "start": -0.5,
                "stop": -1.0,
            },
        },
    },
}
