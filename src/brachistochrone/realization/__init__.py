"""Forward dynamics: the realization by centrodes. The real body of a described system rolled
without slipping on the fixed and moving centrodes of a solved extremal (:mod:`.realize`),
driven by its gravity and thrusts only; the rolling's geometry (:mod:`.rolling`), the body's
1-DOF equation from its generated terms (:mod:`.body_rolling`), the motion on a pair of curves
(:mod:`.curve_rolling`, :mod:`.rolled_motion`), the extremal's curves and their jets
(:mod:`.extremal_centrodes`, :mod:`.extremal_rolling`) and the check of the pose rebuilt from
them (:mod:`.pose_check`)."""
