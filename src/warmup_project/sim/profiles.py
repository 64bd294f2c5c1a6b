"""What the simulator imitates: the real Neato (`neato`) or the course's Gazebo Neato (`gazebo`).

A profile is a plain description; the node reads it to build its Laser and Robot,
to name its frames and to turn commands into wheel speeds. As ../shared/NEATO.md
documents them:

  what                       neato (the robot, the Noetic driver)   gazebo (the course's 2020 sim)
  a missing beam reads       0.0                                    +inf
  which beams return         the real dropouts (sim/laser.py)       every beam that hits something
                                                                    within range
  range noise                2 mm, reported to 1 mm                 Gaussian 10 mm, not rounded
                                                                    (the course's laser model)
  laser frame                base_laser_link                        laser_link
  odometry child frame       base_link                              base_footprint
  speed limit                wheels scaled down together to 0.3     none
                             m/s (neato.wheel_speeds)
  bump                       the switch of the touched sector;      any contact closes all four
                             nothing at the rear
  a scan identical to the    not published (the driver); with       published
  one before                 range noise only a scan with no
                             return repeats exactly, so only that
                             one is held back (noise off, every
                             still robot's scan would be)

The laser's pose on the robot, its 361 beams and its 0.20 m blind zone are the
same in both (NEATO.md names only the frame as different).

    p = profile('gazebo')
    laser = make_laser(p, rng, noise=True)
    robot = make_robot(p, world, rng, noise=True)
    left, right = wheel_speeds(p, v, w)

No rospy here.
"""
import math
from collections import namedtuple

from warmup_project import neato
from warmup_project.sim.laser import Laser, RANGE_NOISE_SIGMA_M, RANGE_RESOLUTION_M
from warmup_project.sim.robot import Robot

DEFAULT_PROFILE = 'neato'
GAZEBO_RANGE_NOISE_SIGMA_M = 0.01       # the course's Gazebo laser: Gaussian, stddev 0.01 m
GAZEBO_LASER_FRAME = 'laser_link'
GAZEBO_ODOM_CHILD_FRAME = 'base_footprint'

Profile = namedtuple('Profile', 'name no_return dropouts range_noise_sigma_m range_resolution_m '
                                'laser_frame odom_child_frame max_wheel_mps bump_model '
                                'repeats_empty_scans')
Profile.__doc__ = """What one kind of Neato looks like from outside: no_return (a missing beam's
value), dropouts (sim/laser.py's model), range noise and resolution (m), laser_frame,
odom_child_frame, max_wheel_mps (inf: no limit), bump_model (sim/robot.py's),
repeats_empty_scans (False: a scan with no return, the same as the one published before, is
not published, as the Neato's driver publishes no scan identical to the one before)."""

PROFILES = {
    # dropouts per_scan, not the laser's own 'surface' (persistent, as on the robot): a whole
    # wall may stay dark in it, which the wall follower and the obstacle avoider do not cope
    # with yet (~dropouts:=surface asks for it)
    'neato': Profile('neato', neato.NO_RETURN, 'per_scan', RANGE_NOISE_SIGMA_M, RANGE_RESOLUTION_M,
                     neato.LASER_FRAME, neato.BASE_FRAME, neato.MAX_WHEEL_MPS, 'neato', False),
    'gazebo': Profile('gazebo', math.inf, 'none', GAZEBO_RANGE_NOISE_SIGMA_M, 0.0,
                      GAZEBO_LASER_FRAME, GAZEBO_ODOM_CHILD_FRAME, math.inf, 'gazebo', True),
}


def profile(name=DEFAULT_PROFILE):
    """The Profile of this name; ValueError naming the choices for any other."""
    try:
        return PROFILES[name]
    except (KeyError, TypeError):
        raise ValueError('profile %r: want one of %s' % (name, ', '.join(sorted(PROFILES))))


def laser_kwargs(p):
    """Laser's keyword arguments for profile p."""
    return dict(no_return=p.no_return, dropouts=p.dropouts,
                range_noise_sigma_m=p.range_noise_sigma_m,
                range_resolution_m=p.range_resolution_m)


def robot_kwargs(p):
    """Robot's keyword arguments for profile p."""
    return dict(bump_model=p.bump_model)


def make_laser(p, rng=None, noise=True, **overrides):
    """A Laser as profile p's; overrides (e.g. stale_repeat) win over the profile."""
    kwargs = laser_kwargs(p)
    kwargs.update(overrides)
    return Laser(rng, noise=noise, **kwargs)


def make_robot(p, world, rng=None, noise=True, **overrides):
    """A Robot as profile p's; overrides win over the profile."""
    kwargs = robot_kwargs(p)
    kwargs.update(overrides)
    return Robot(world, rng, noise=noise, **kwargs)


def wheel_speeds(p, linear_mps, angular_radps):
    """(left, right) wheel speeds in m/s for a command, as profile p's driver computes them.

    Every finite command becomes wheel speeds (left = v - w * 0.124, right = v + w * 0.124);
    where a wheel would exceed p.max_wheel_mps both are scaled down by the same factor.
    Non-finite input gives (0, 0).
    """
    if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
        return 0.0, 0.0
    left = linear_mps - angular_radps * neato.HALF_WHEEL_BASE_M
    right = linear_mps + angular_radps * neato.HALF_WHEEL_BASE_M
    biggest = max(abs(left), abs(right))
    if biggest > p.max_wheel_mps:
        scale = p.max_wheel_mps / biggest
        left, right = left * scale, right * scale
    return left, right
