#!/usr/bin/python3
"""The simulator's laser beside the real Neato's: how close does neato_sim's model come?

    PYTHONPATH=src /usr/bin/python3 tools/sim_vs_bags.py [--bags DIR] [--out FILE]
                                                         [--scans N] [--seed N] [--no-stale]

No ROS master: the recordings are read with the rosbag Python API, and the simulator's
scans come straight from its pure classes (world, sim.laser, sim.person) in the
room, corridor and person worlds. Both go through the same statistics
(warmup_project.tools.scan_stats):

  returns        share of the 360 distinct beams holding a return, mean over scans
  blind          scans with no return at all (left out of the run statistics)
  missing runs   lengths of the runs of missing beams round the circle: median, 90th
                 and 99th percentile, longest
  return runs    the same for the runs of returns: median, 90th percentile
  range          median of the returned ranges, m
  nearest        the nearest return of all, and the median of each scan's nearest, m
  flat residual  median RMS residual of local line fits on 7 consecutive returns, mm
                 (range noise where the window lies on a flat wall)
  still noise    a still robot's returns against their beam's median over the run, mm
                 (static recordings, and the simulator at a fixed pose)
  stale          share of a still robot's returns equal to the same beam's previous
                 return (the 2017 driver re-sends readings the laser has not refreshed)
  persistence    share of a still robot's missing beams still missing in the next scan

The still recordings are the 2017 driver's, which re-sends readings the laser has not
refreshed; the simulator's still robot is measured with the laser's stale_repeat mode at
STALE_REPEAT_2017 (off by default in neato_sim), unless --no-stale. The spread poses are
independent of each other, so they are scanned without stale repeats.

Prints a markdown report (per-recording and per-world figures, then the pooled figures
side by side with a verdict) and writes it to --out (default artifacts/sim_vs_bags.md).
Exits 2 with a message when the recordings are not found.
"""
import argparse
import glob
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src'))

import numpy as np  # noqa: E402

from warmup_project.geometry import Pose2D  # noqa: E402
from warmup_project.neato import ROBOT_RADIUS_M, SCAN_TIME_S  # noqa: E402
from warmup_project.sim.laser import STALE_REPEAT_2017, Laser  # noqa: E402
from warmup_project.sim.person import Person  # noqa: E402
from warmup_project.world import load_world  # noqa: E402
from warmup_project.tools import scan_stats as ss  # noqa: E402

DEFAULT_BAGS = os.path.join(ROOT, '..', 'shared', 'bags')
DEFAULT_OUT = os.path.join(ROOT, 'artifacts', 'sim_vs_bags.md')
SCAN_TOPIC = '/scan'
STILL_BAGS = ss.STILL_RECORDINGS
SIM_WORLDS = ('room', 'corridor', 'person')
DEFAULT_SIM_SCANS = 400           # per world, from poses spread over the free space
DEFAULT_STILL_SCANS = 200         # per world, from the world's start pose (about 40 s at 5 Hz)
DEFAULT_SEED = 11
POSE_CLEARANCE_M = 0.3            # a sampled pose keeps this far from walls and legs
MAX_POSE_TRIES = 10000
PERSON_STEPS_PER_SCAN = 4         # the person walks in steps of SCAN_TIME_S / this
STILL_STREAM = 7                  # the still robot's laser draws from its own stream of the seed
MM_PER_M = 1000.0
PERCENT = 100.0

# The verdict: each pooled figure of the simulator against the recordings'. (key, label,
# kind, tolerance, why): kind 'abs' = |sim - real| <= tol; 'rel' = |sim - real| <= tol * real;
# 'ratio' = real / tol <= sim <= real * tol.
CHECKS = (
    ('blind_share', 'blind scans (no return), share', 'abs', 0.01,
     'a blind scan stops a controller: rare on the robot'),
    ('returns', 'returns, share of beams', 'abs', 0.06,
     'the recordings\' per-bag means spread about +-0.07 round the pooled one'),
    ('miss_median', 'missing run, median (beams)', 'abs', 2.0, 'per-bag medians are 6 to 10'),
    ('miss_p90', 'missing run, 90th pct (beams)', 'rel', 0.25,
     'per-bag values of the moving bags spread about +-20 %'),
    ('miss_p99', 'missing run, 99th pct (beams)', 'rel', 0.35,
     'the tail: a few long runs over empty space or a dark surface'),
    ('miss_longest', 'missing run, longest (beams)', 'rel', 0.5,
     'one extreme value per set: only the order of magnitude'),
    ('hit_median', 'return run, median (beams)', 'abs', 2.0, 'as for the missing runs'),
    ('hit_p90', 'return run, 90th pct (beams)', 'rel', 0.25, 'as for the missing runs'),
    ('range_median', 'returned range, median (m)', 'rel', 0.35,
     'depends on the room: the recordings\' rooms are not our worlds'),
    ('nearest_min', 'nearest return of all (m)', 'abs', 0.02,
     'the laser\'s blind zone: nothing nearer than 0.20 m'),
    ('flat_mm', 'flat-wall residual, median (mm)', 'ratio', 2.0,
     'range noise within a factor of 2'),
    ('still_mm', 'still-robot range noise (mm)', 'ratio', 2.0,
     'range noise within a factor of 2'),
    ('stale', 'stale repeats, still robot', 'abs', 0.15,
     'repeats of a reading that was not refreshed'),
    ('persistence', 'missing persistence, still robot', 'abs', 0.15,
     'whether dropouts stay on the same beams from scan to scan'),
)


class Figures(object):
    """Every statistic of one set of scans (a recording, a world, or a pool of them).

    scans: list of (ranges, angle_min_rad, angle_increment_rad); still: list of the
    ranges of a still robot's consecutive scans (may be empty).
    """

    def __init__(self, name, scans, still=()):
        self.name = name
        ranges = [s[0] for s in scans]
        self.scans = len(ranges)
        fractions = ss.return_fractions(ranges)
        miss, hit = ss.missing_and_hit_runs(ranges)
        self.miss = ss.run_summary(miss)
        self.hit = ss.run_summary(hit)
        returned = ss.returned_ranges(ranges)
        nearest = ss.nearest_returns(ranges)
        residuals = [x for r, a0, da in scans for x in ss.flat_wall_residuals_m(r, a0, da)]
        still = list(still)
        noise = ss.static_noise(still) if still else ss.NoiseSummary(math.nan, math.nan, 0)
        self.values = {
            'returns': float(np.mean(fractions)) if len(fractions) else math.nan,
            'returns_lo': float(np.min(fractions)) if len(fractions) else math.nan,
            'returns_hi': float(np.max(fractions)) if len(fractions) else math.nan,
            'miss_median': self.miss.median, 'miss_p90': self.miss.p90,
            'miss_p99': self.miss.p99, 'miss_longest': float(self.miss.longest),
            'blind': float(ss.blind_scans(ranges)),
            'blind_share': float(ss.blind_scans(ranges)) / max(len(ranges), 1),
            'hit_median': self.hit.median, 'hit_p90': self.hit.p90,
            'range_median': float(np.median(returned)) if len(returned) else math.nan,
            'nearest_min': float(nearest.min()) if len(nearest) else math.nan,
            'nearest_median': float(np.median(nearest)) if len(nearest) else math.nan,
            'flat_mm': float(np.median(residuals)) * MM_PER_M if residuals else math.nan,
            'still_mm': noise.sigma_m * MM_PER_M,
            'stale': noise.stale_fraction,
            'persistence': ss.missing_persistence(still) if still else math.nan,
        }

    def __getitem__(self, key):
        return self.values[key]


# --- the recordings -------------------------------------------------------------------------

def read_bag_scans(path):
    """[(ranges, angle_min, angle_increment)] of the recording's /scan."""
    import rosbag
    with rosbag.Bag(path) as bag:
        return [(np.asarray(m.ranges, dtype=float), m.angle_min, m.angle_increment)
                for _, m, _ in bag.read_messages(topics=[SCAN_TOPIC])]


def bag_figures(bags_dir):
    """[Figures per recording], Figures of all of them pooled.

    The pool's scan figures (returns, runs, ranges) are the moving recordings': like the
    simulator's pool, scans from many poses. A still recording is one pose scanned 220-240
    times; pooled, the two would weigh a quarter of the recordings' figures with what one
    spot of one room shows (a dark sector of 200-280 beams, in every scan). They count in
    the still-robot figures (noise, stale repeats, persistence), against the simulator's
    still robot, and each keeps its own row."""
    paths = sorted(glob.glob(os.path.join(bags_dir, '*.bag')))
    per_bag, pooled, pooled_still = [], [], []
    for path in paths:
        name = os.path.splitext(os.path.basename(path))[0]
        scans = read_bag_scans(path)
        still = [s[0] for s in scans] if name in STILL_BAGS else []
        per_bag.append(Figures(name, scans, still))
        if name not in STILL_BAGS:
            pooled += scans
        pooled_still.append(still)
    return per_bag, pooled_figures('recordings, all', pooled, pooled_still)


def pooled_figures(name, scans, still_runs):
    """Figures of pooled scans; the still-robot figures are pooled run by run (a run's
    beam medians are its own), so they are averaged weighted by samples."""
    fig = Figures(name, scans)
    noises = [(ss.static_noise(s), ss.missing_persistence(s)) for s in still_runs if s]
    if noises:
        weights = np.array([n.samples for n, _ in noises], dtype=float)
        fig.values['still_mm'] = float(np.sqrt(np.average([n.sigma_m ** 2 for n, _ in noises],
                                                          weights=weights))) * MM_PER_M
        fig.values['stale'] = float(np.average([n.stale_fraction for n, _ in noises],
                                               weights=weights))
        fig.values['persistence'] = float(np.mean([p for _, p in noises]))
    return fig


# --- the simulator --------------------------------------------------------------------------

def inside_walls(world, x, y):
    """Even-odd rule over all wall segments: inside a room, outside a corridor's island.

    A world without walls has no inside: every point counts.
    """
    seg = world.segments
    if not len(seg):
        return True
    x1, y1, x2, y2 = seg.T
    straddles = (y1 > y) != (y2 > y)
    with np.errstate(divide='ignore', invalid='ignore'):
        cross_x = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    return bool(np.count_nonzero(straddles & (cross_x > x)) % 2)


def free_pose(world, rng, legs=None):
    """A random pose inside the walls, POSE_CLEARANCE_M clear of everything."""
    pts = world.segments.reshape(-1, 2) if len(world.segments) else world.obstacles[:, :2]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    for _ in range(MAX_POSE_TRIES):
        x, y = rng.uniform(lo, hi)
        if not inside_walls(world, x, y) or world.distance_to_nearest(x, y) < POSE_CLEARANCE_M:
            continue
        if legs is not None and len(legs) and \
                np.min(np.hypot(legs[:, 0] - x, legs[:, 1] - y) - legs[:, 2]) < POSE_CLEARANCE_M:
            continue
        return Pose2D(x, y, rng.uniform(-math.pi, math.pi))
    raise RuntimeError('no free pose found in world %s' % world.name)


class Walker(object):
    """The world's person, if any, walking on between scans; legs() is None without one."""

    def __init__(self, world):
        self.person = Person(world.person) if world.person is not None else None

    def legs(self, robot_xy):
        if self.person is None:
            return None
        dt = SCAN_TIME_S / PERSON_STEPS_PER_SCAN
        for _ in range(PERSON_STEPS_PER_SCAN):
            self.person.step(dt, robot_xy, ROBOT_RADIUS_M)
        return self.person.legs()


def sim_figures(world_name, scans, still_scans, seed, stale=True):
    """Figures of a world: scans from spread poses (independent poses: no stale repeats),
    and a still robot at the start pose (with the 2017 driver's stale repeats, as the still
    recordings are that driver's, unless stale is False)."""
    world = load_world(world_name)
    rng = np.random.default_rng(seed)
    laser = Laser(np.random.default_rng(seed + 1))
    walker = Walker(world)
    spread = []
    for _ in range(scans):
        # the legs are where the person was last; the robot is placed clear of them
        legs = walker.person.legs() if walker.person is not None else None
        pose = free_pose(world, rng, legs)
        legs = walker.legs((pose.x, pose.y))
        spread.append((laser.scan(world, pose, legs), ss.SCAN_ANGLE_MIN_RAD, ss.SCAN_INCREMENT_RAD))
    # the still recordings are the 2017 driver's, which re-sends readings not refreshed
    still_laser = Laser(np.random.default_rng([seed, STILL_STREAM]),
                        stale_repeat=STALE_REPEAT_2017 if stale else 0.0)
    walker = Walker(world)
    start = world.robot_start
    still = [still_laser.scan(world, start, walker.legs((start.x, start.y)))
             for _ in range(still_scans)]
    return spread, still


# --- the report -----------------------------------------------------------------------------

def fmt(value, digits=2, scale=1.0, suffix=''):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return '-'
    return ('%.' + str(digits) + 'f%s') % (value * scale, suffix)


def detail_table(rows):
    head = ('| set | scans (blind) | returns, mean (min-max) '
            '| missing run median / p90 / p99 / longest | return run median / p90 | range median m | nearest m: min / median '
            '| flat residual mm | still noise mm | stale | persistence |')
    lines = [head, '|' + '---|' * (head.count('|') - 1)]
    for f in rows:
        lines.append('| %s | %d (%d) | %s (%s-%s) | %s / %s / %s / %s | %s / %s | %s | %s / %s '
                     '| %s | %s | %s | %s |' % (
                         f.name, f.scans, f['blind'], fmt(f['returns']), fmt(f['returns_lo']),
                         fmt(f['returns_hi']), fmt(f['miss_median'], 0), fmt(f['miss_p90'], 0),
                         fmt(f['miss_p99'], 0),
                         fmt(f['miss_longest'], 0), fmt(f['hit_median'], 0), fmt(f['hit_p90'], 0),
                         fmt(f['range_median']), fmt(f['nearest_min']), fmt(f['nearest_median']),
                         fmt(f['flat_mm'], 1), fmt(f['still_mm'], 1), fmt(f['stale']),
                         fmt(f['persistence'])))
    return lines


def verdict(kind, tol, real, sim):
    """(close?, text) of one check."""
    if math.isnan(real) or math.isnan(sim):
        return False, 'not measured'
    if kind == 'abs':
        ok = abs(sim - real) <= tol
        return ok, '%s (within +-%g)' % ('close' if ok else 'off by %+.2f' % (sim - real), tol)
    if kind == 'rel':
        ok = abs(sim - real) <= tol * abs(real)
        return ok, '%s (within +-%d %%)' % ('close' if ok else 'off by %+.0f %%'
                                            % (PERCENT * (sim - real) / real), PERCENT * tol)
    ratio = sim / real if real else math.inf
    ok = 1.0 / tol <= ratio <= tol
    return ok, '%s (within x%g)' % ('close' if ok else 'x%.1f' % ratio, tol)


def verdict_table(real, sim):
    lines = ['| figure | recordings | simulator | verdict | tolerance, why |',
             '|---|---|---|---|---|']
    closes = 0
    for key, label, kind, tol, why in CHECKS:
        digits = 3 if key in ('returns', 'stale', 'persistence', 'nearest_min', 'blind_share') \
            else 1
        ok, text = verdict(kind, tol, real[key], sim[key])
        closes += ok
        lines.append('| %s | %s | %s | %s | %s |' % (label, fmt(real[key], digits),
                                                    fmt(sim[key], digits), text, why))
    return lines, closes


def report(bags, bag_pool, sims, sim_pool):
    lines = ['# neato_sim\'s laser against the real Neato recordings', '',
             'Made by `tools/sim_vs_bags.py` (no master: the bags through the rosbag API, the '
             'simulator through its pure classes, the same statistics for both; '
             'src/warmup_project/tools/scan_stats.py says how each is measured). '
             'Still-robot figures: the recordings %s; the simulator at each world\'s start pose.'
             % ', '.join(STILL_BAGS), '', '## Per recording and per world', '']
    lines += detail_table(bags + [bag_pool] + sims + [sim_pool])
    table, closes = verdict_table(bag_pool, sim_pool)
    lines += ['', '## Pooled: the simulator against the recordings', ''] + table
    lines += ['', '%d of %d figures close.' % (closes, len(CHECKS))]
    return lines, closes


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--bags', default=os.environ.get('WARMUP_BAGS') or DEFAULT_BAGS,
                        help='folder of the .bag recordings (default $WARMUP_BAGS or '
                             '<repo>/../shared/bags)')
    parser.add_argument('--out', default=DEFAULT_OUT, help='markdown file to write')
    parser.add_argument('--scans', type=int, default=DEFAULT_SIM_SCANS,
                        help='simulated scans per world from spread poses')
    parser.add_argument('--still-scans', type=int, default=DEFAULT_STILL_SCANS,
                        help='simulated scans per world from the start pose')
    parser.add_argument('--seed', type=int, default=DEFAULT_SEED)
    parser.add_argument('--no-stale', action='store_true',
                        help='the still robot without the 2017 driver\'s stale repeats')
    args = parser.parse_args(argv)
    bags_dir = os.path.abspath(args.bags)
    if not glob.glob(os.path.join(bags_dir, '*.bag')):
        sys.stderr.write('sim_vs_bags: no recordings (*.bag) in %s; set WARMUP_BAGS or --bags\n'
                         % bags_dir)
        return 2
    try:
        import rosbag  # noqa: F401
    except ImportError:
        sys.stderr.write('sim_vs_bags: the rosbag Python package is missing; run with '
                         '/usr/bin/python3\n')
        return 2
    bags, bag_pool = bag_figures(bags_dir)
    sims, pool, still_runs = [], [], []
    for i, name in enumerate(SIM_WORLDS):
        spread, still = sim_figures(name, args.scans, args.still_scans, args.seed + 2 * i,
                                    stale=not args.no_stale)
        sims.append(Figures('sim: ' + name, spread, still))
        pool += spread
        still_runs.append(still)
    sim_pool = pooled_figures('simulator, all', pool, still_runs)
    lines, _ = report(bags, bag_pool, sims, sim_pool)
    text = '\n'.join(lines) + '\n'
    sys.stdout.write(text)
    out_dir = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(out_dir, exist_ok=True)
    with open(args.out, 'w') as f:
        f.write(text)
    sys.stderr.write('written %s\n' % args.out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
