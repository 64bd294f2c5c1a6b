"""Where the person is, one Neato scan at a time. Pure: numpy in, plain numbers out, no rospy.

Two estimators with the same face, so a controller or the bag report can use either:

    est = PersonTracker()                     # or CentroidBaseline()
    person = est.update(scan_xy, time_s, odom_pose)   # -> PersonEstimate or None

This module gathers the public names of the modules that hold them:
  - perception.legs: clusters, leg and leg-pair candidates (detect), PersonEstimate;
  - perception.wall_runs: walls (straight runs) taken out before the legs are looked for;
  - perception.background: what stays put, from the scans before (StaticBackground);
  - perception.other_walkers: the walkers beside the track, not to be taken (OtherWalkers);
  - perception.person_tracker: PersonTracker, the tracker the follower runs;
  - perception.centroid_baseline: CentroidBaseline, the 2017 project's centre of mass.
"""
from warmup_project.perception.background import StaticBackground  # noqa: F401
from warmup_project.perception.centroid_baseline import (  # noqa: F401
    CentroidBaseline, in_window, window_centroid)
from warmup_project.perception.legs import (  # noqa: F401
    CENTROID, CLUSTER_GAP_M, COAST, LEG, LEG_CENTRE_OFFSET_M, LEG_FLAT_MAX_M, LEG_MAX_WIDTH_M,
    LEG_RADIUS_M, LEG_SEPARATION_M, MAX_PERSON_SPEED_MPS, MAX_ROUND_RADIUS_M, MIN_RANGE_M,
    PAIR, PAIR_MAX_M, PAIR_MIN_M, ROUND_MIN_POINTS, ROUND_RMS_M, STRAIGHT_MIN_POINTS,
    STRAIGHT_RMS_M, STRONG_LEG_ALONE_POINTS, STRONG_LEG_POINTS, STRONG_WIDE_POINTS, WIDE,
    WIDE_MAX_M, WIDE_MIN_M, Candidate, PersonEstimate, clusters, detect,
    fit_circle, is_big_round, is_straight, person_candidates, sort_by_bearing)
from warmup_project.perception.person_tracker import (  # noqa: F401
    ACQUIRE_BEARING_RAD, ACQUIRE_RANGE_M, ALPHA, BETA, COAST_HOLD_S, COAST_S,
    COAST_VELOCITY_TAU_S, COAST_WALK_MPS, CONFIRM_SCANS, CONFIRM_STRONG, GATE_GROWTH_MPS,
    GATE_M, LEG_ONLY_PENALTY_M, MAX_TENTATIVE, ODOM_JUMP_M, ODOM_JUMP_RAD, OUTAGE_GAP_S,
    OUTAGE_MAX_S, REACQUIRE_M, REACQUIRE_MAX_M, REACQUIRE_S, REACQUIRE_WALK_MPS,
    PersonTracker)
from warmup_project.perception.wall_runs import (  # noqa: F401
    SENSOR_XY, WALL_EXTEND_M, WALL_MAX_GAP_M, WALL_MAX_GAP_RAD, WALL_MAX_LINES,
    WALL_MIN_LENGTH_M, WALL_MIN_POINTS, WALL_TOL_M, Wall, find_walls)
