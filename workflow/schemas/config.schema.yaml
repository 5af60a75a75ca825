$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  Configuration of the brachistochrone replication (see config/README.md). Every key is
  required and no other key is allowed; config/config.yaml gives them all, and a file of
  overrides (--configfile) or --config changes some. This schema gives each key its type,
  bounds and description, but for the paper's parameters (params, boundary), whose
  description and bounds are read from config/systems/paper.yaml (brachistochrone.settings.schema
  adds them); the defaults are in src/brachistochrone/core/defaults.py, and
  config/config.yaml and config/README.md are generated from these
  (python -m brachistochrone.settings.docs --write). The workflow rejects a configuration with
  one line per violation, naming the key, the value and what is allowed
  (src/brachistochrone/settings/validate.py, which also checks what a schema cannot: finite
  numbers, q3_final_over_pi != 0). The first sentence of a description is the meaning quoted
  in such a line and the comment of the key in config/config.yaml.
type: object
additionalProperties: false
required: [run, system, model, params, boundary, energies, solver, critical, analysis, figures, study, sweep, direct, maps]
properties:
  run:
    type: string
    pattern: "^[A-Za-z0-9][A-Za-z0-9._-]*$"
    description: >-
      Name of this run: the paper's configuration is the run 'paper' (results in results/ and
      paper_figures/); a configuration whose params, boundary or model differ from the paper's
      must name its own run, which then writes under results/runs/<run>/ and
      paper_figures/runs/<run>/
  system:
    type: string
    minLength: 1
    description: >-
      System description file (config/systems/README.md): the paper's disk by default. Another
      system (one of config/systems/ or a file of your own) is a run of its own (name it with
      run); its parameters are its file's, those set under params replacing them by name, and
      its model is its derived equations (or a variant its file declares); the keys boundary
      and the comparison with the printed paper are the paper's only.
  model:
    type: string
    # Its allowed names are the models of the run's system description, filled in as the
    # schema is read (brachistochrone.settings.schema.load); the paper's: as_printed, consistent.
    description: >-
      Model variant of eq. (18). The variant as_printed is eq. (18) exactly as printed (Table 1
      was computed with it); consistent lets the control moment act through the inertia
      (M + 2m) R^2 of eq. (4).
  params:
    type: object
    description: >-
      Physical parameters, eq. (40). The meaning, unit and sign of each are those of the
      parameter of its name in config/systems/paper.yaml, where they are written once.
    additionalProperties: false
    required: [M, m0, k, v_r, R, g, a]
    # Each key's description and the bounds of its sign (positive: > 0, nonnegative: >= 0)
    # are added from config/systems/paper.yaml as the schema is read
    # (brachistochrone.settings.schema.load); here they have their type only.
    properties:
      M: {type: number}
      m0: {type: number}
      k: {type: number}
      v_r: {type: number}
      R: {type: number}
      g: {type: number}
      a: {type: number}
  boundary:
    type: object
    description: >-
      Final position, eq. (13): the paper's is q1 = 0.7 a, q2 = 0, q3 = pi/2. The initial
      position is q = 0, eq. (12). Each key's meaning and unit are those of the parameter of
      its name in config/systems/paper.yaml.
    additionalProperties: false
    required: [q1_final_over_a, q2_final, q3_final_over_pi]
    # Each key's description is added from config/systems/paper.yaml as the schema is read.
    properties:
      q1_final_over_a: {type: number}
      q2_final: {type: number}
      q3_final_over_pi: {type: number}
  energies:
    type: array
    minItems: 1
    uniqueItems: true
    description: >-
      Initial energies E0 [J] of eq. (12), in table order, each at most once. Each is a
      number in (0, 1e6] (at 1e6 J the disk crosses 0.7 m in a few ms) or the word critical
      (the computed energy at which min_t F_N first reaches zero). An energy above the
      critical one is solved, but its solution.json says above_critical: true with a warning:
      the unilateral constraint of the fixed centrode would have to pull (F_N < 0).
    items:
      oneOf:
        - {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
        - {type: string, const: critical}
  solver:
    type: object
    description: >-
      Shooting integration (DOP853, backward from t_f) and output sampling. rtol, atol and
      backend apply to every solve of the run; a stored solution is rebuilt with the setting
      its record holds, and every record made from a solve (and provenance.json) holds rtol,
      atol, backend and backend_used (what auto resolved to).
    additionalProperties: false
    required: [rtol, atol, trajectory_points, backend]
    properties:
      rtol: {type: number, minimum: 1.0e-13, maximum: 1.0e-10, description: "Relative tolerance of the DOP853 integration [-]. Below 1e-13 DOP853 meets its floor 100 eps = 2.2e-14 (scipy clamps it); above 1e-10 t_f drifts towards the 1e-9 s that the tolerance-halving check allows (rtol 1e-9 moves t_f by 1.3e-10 s at E0 = 201 J, 1e-8 by 2.1e-9 s)."}
      atol: {type: number, minimum: 1.0e-13, maximum: 1.0e-10, description: "Absolute tolerance of the DOP853 integration (states of order 1: m, m/s, rad/s) [-]; same range as rtol."}
      trajectory_points: {type: integer, minimum: 11, maximum: 200001, description: "Points of each stored trajectory, uniform in t [-]."}
      backend: {type: string, enum: [auto, native, scipy], description: "Integrator of the shooting: native (DOP853 in C, needs a C compiler), scipy (solve_ivp, no compiler, about 30x slower per solve), auto (native where a C compiler works or the library is cached, else scipy with a warning). It serves every solve of the run; native is compiled at run time ($CC or cc) unless its library is cached; scipy takes the same steps (SCIPY_SLOWDOWN of brachistochrone.solving.shooting)."}
  critical:
    type: object
    description: >-
      Search for the critical energy, where min_t F_N first reaches zero: Newton's method in
      E0 from search_start, with the exact derivative of min_t F_N |v_b| (the shooting
      tangent and the envelope theorem); where that still rises with E0 the search steps up
      by the factor growth instead.
    additionalProperties: false
    required: [search_start, growth]
    properties:
      search_start: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "Energy [J] where the search starts; min_t F_N must be positive there (checked when the search runs). At most 1e4 J, where the search gives up."}
      growth: {type: number, exclusiveMinimum: 1, maximum: 2, description: "Factor of the upward step while min_t F_N |v_b| still rises with E0 [-] (Newton's step would go the wrong way there; from the paper's search_start it never does)."}
  analysis:
    type: object
    description: >-
      Sampling of each solved case for the tables behind Figures 2-6 and the Kelley check
      (eq. 39): a uniform grid bisected until the monitored quantities change slowly (near
      the critical energy the reactions of eq. (44) change within ~0.1 ms).
    additionalProperties: false
    required: [grid_points, max_turn_deg, max_reaction_step, max_log_mu_step, mu_floor, max_rounds]
    properties:
      grid_points: {type: integer, minimum: 11, maximum: 200001, description: "Points of the uniform base grid on [0, t_f] [-]."}
      max_turn_deg: {type: number, exclusiveMinimum: 0, maximum: 30, description: "Largest turn of the tangent of the fixed centrode between neighbouring samples [deg]."}
      max_reaction_step: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "Largest change of F_T or F_N between samples, as a fraction of max |u| [-]."}
      max_log_mu_step: {type: number, exclusiveMinimum: 0, maximum: 1, description: "Largest change of log10 of the friction coefficient |F_T|/F_N between samples [decades]."}
      mu_floor: {type: number, exclusiveMinimum: 0, maximum: 1, description: "Friction coefficients below this are not resolved, the bottom of Figure 4 [-]. Where F_T crosses zero log10 |F_T|/F_N dives to minus infinity, which no grid resolves."}
      max_rounds: {type: integer, minimum: 0, maximum: 60, description: "Bisection rounds at most [-]; the finest spacing is the uniform one over 2**max_rounds."}
  figures:
    type: object
    description: Choices of the paper's Figures 2-6.
    additionalProperties: false
    required: [centrode_energies]
    properties:
      centrode_energies:
        type: array
        minItems: 1
        uniqueItems: true
        description: >-
          Energies E0 [J] (or the word critical) whose centrodes and paths of A, B, C Figure 6
          draws, one panel each; one that is not among energies is solved for the figure
          alone. The paper's: 90 and 150 J.
        items:
          oneOf:
            - {type: number, exclusiveMinimum: 0}
            - {type: string, const: critical}
  study:
    type: object
    description: >-
      Parameter study (workflow/rules/study.smk, target `study`; not part of rule all): every
      energy at every mass rate k, one independent job each, the other parameters as in
      params. A small grid by default; config/study.yaml is a larger one for a cluster.
    additionalProperties: false
    required: [energies, k]
    properties:
      energies:
        type: array
        minItems: 1
        uniqueItems: true
        description: Initial energies E0 [J], eq. (12), of the study (numbers only).
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}
      k:
        type: array
        minItems: 1
        uniqueItems: true
        description: Mass rates k [kg/s] of eq. (1) of the study, each replacing params.k.
        items: {type: number, minimum: 0}
  sweep:
    type: object
    description: >-
      Energy sweep (rule sweep, part of the default run): t_f, the final velocities, min_t F_N
      and max_t |F_T|/F_N on a uniform grid of E0 from low to the computed critical energy,
      solved by continuation in one job.
    additionalProperties: false
    required: [low, points]
    properties:
      low: {type: number, exclusiveMinimum: 0, description: "Lowest energy of the sweep [J], eq. (12); below the critical energy."}
      points: {type: integer, minimum: 2, maximum: 100000, description: "Grid points, both ends included [-]."}
  direct:
    type: object
    description: >-
      The independent direct method (workflow/rules/direct.smk, target `direct`; not part of
      rule all): each case of every model of the run's system by Radau collocation + IPOPT with
      mesh refinement, and its multistart, which solves each case again from random smooth paths
      on the refined mesh and on it bisected, and says whether any start finds a t_f below the
      extremal's.
    additionalProperties: false
    required: [multistart, bounded_control]
    properties:
      multistart:
        type: object
        description: "The multistart: starts per model and case, drawn from one seed, solved chunk starts per job."
        additionalProperties: false
        required: [seed, starts, chunk, max_iter]
        properties:
          seed: {type: integer, minimum: 0, description: "Seed of the random starts [-]; the same seed gives the same starts, however they are chunked."}
          starts: {type: integer, minimum: 1, maximum: 10000, description: "Random starts per model and case [-]. Each the straight line plus low-order sine modes from q = 0 to q_f, with t_f log-uniform in 0.25 to 4 times the straight-line guess's."}
          chunk: {type: integer, minimum: 1, maximum: 10000, description: "Starts per job, at most [-]; the job builds one NLP per mesh and solves its starts on it."}
          max_iter: {type: integer, minimum: 1, maximum: 100000, description: "IPOPT iterations per start on the refined mesh, at most [-]; on the bisected mesh, warm-started, at most this and 100. A start that needs more fails (and changes no verdict)."}
      bounded_control:
        type: object
        description: >-
          The printed model's minimum time under bounded controls (ERRATUM entry 4): |u1|, |u2| <= U
          in N and |u3| <= U in N m, zero power along the path, solved by the direct method for each
          bound at each energy, one job per energy, and compared with its Table 1 t_f and with the
          limit of impulsive (unbounded) controls.
        additionalProperties: false
        required: [bounds, energies]
        properties:
          bounds: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}, description: "The bounds U [N] (N m for u3), the same number for the three controls; Table 1's extremals need at most 771 N, so from 1000 N on they are feasible and their t_f is an upper bound."}
          energies: {type: array, minItems: 1, uniqueItems: true, items: {oneOf: [{type: number, exclusiveMinimum: 0, maximum: 1.0e+6}, {type: string, const: critical}]}, description: "Initial energies E0 [J] of the bounded solves; those among energies are solved (their Table 1 t_f is the run's, which the bounded one is compared with), the others skipped. critical is the printed model's computed critical energy."}
  maps:
    type: object
    description: >-
      Maps over the design parameters (workflow/rules/maps.smk, target `maps`; not part of rule
      all): the critical energy E0c, or t_f at chosen energies, over a grid of one or two of the
      parameters of eq. (40), the others as in params, for each chosen model. A run of a system
      of the user's maps its own parameters by name, and only the maps and curves it configures
      (these defaults are the paper's). Each map is solved
      by continuation along its grid in chunks, one job per chunk, and written to
      results/maps/<map>.csv and paper_figures/maps/<map>.{pdf,png}. config/maps.yaml adds a
      map of 10^4 points for a cluster.
    additionalProperties: false
    required: [chunk_points, grids, curves]
    properties:
      chunk_points: {type: integer, minimum: 1, maximum: 100000, description: "Grid points of a map per job, at most [-]; the continuation runs inside a job, from point to neighbouring point, so a chunk costs one job start (about 0.2 s) and a solve per point (milliseconds)."}
      grids:
        type: object
        description: "The maps, by name (the name of its table and figure): each with quantity, models, energies and axes."
        propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [quantity, models, energies, axes]
          properties:
            quantity: {type: string, enum: [E0c, tf], description: "What the map shows: E0c, the critical energy in J (where min_t F_N reaches 0), or tf, the final time in s at each of energies."}
            models: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "Model variants of eq. (18) mapped, each a row per grid point."}
            energies: {type: array, uniqueItems: true, maxItems: 100, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}, description: "Initial energies E0 [J], eq. (12), of a map of t_f (empty for a map of E0c)."}
            axes:
              type: object
              minProperties: 1
              maxProperties: 2
              # The names allowed here and as a curve's parameter are the parameters of the
              # run's system, added as the schema is read (brachistochrone.settings.schema:
              # the paper's, config/systems/paper.yaml; a system's in its run).
              propertyNames: {type: string}
              description: "The one or two varied parameters (keys of params or boundary; a system's own parameters in its run), each a uniform grid from low to high with points values, both ends included."
              additionalProperties:
                type: object
                additionalProperties: false
                required: [low, high, points]
                properties:
                  low: {type: number, description: "First value of the parameter, in its unit of params or boundary."}
                  high: {type: number, description: "Last value; above low when points > 1, equal to it when points = 1."}
                  points: {type: integer, minimum: 1, maximum: 10000, description: "Values of the parameter, both ends included [-]."}
      curves:
        type: object
        description: "The critical energy along one parameter, by name (the name of its table and figure): a curve continued on the augmented system (shooting residual = 0, F_N = 0 at the minimum over the motion), from start to stop, with the points where it turns or the minimum jumps to another time or an end of the motion."
        propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [models, parameter, start, stop]
          properties:
            models: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "Model variants of eq. (18) whose curves are followed."}
            parameter: {type: string, description: "The parameter along which the curve is followed (a key of params or boundary; a system's own parameter in its run)."}
            start: {type: number, description: "Where the curve starts (from a cold start), in the parameter's unit."}
            stop: {type: number, description: "Where it ends, above or below start."}
