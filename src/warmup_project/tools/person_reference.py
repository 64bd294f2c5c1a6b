"""Score a person tracker's run against a hindsight reference (../shared/bags/labels).

A reference CSV has one row per scan: t (s since the bag's first message, bag_report's
clock), x_m, y_m (the person's centre in base_link, empty when unknown), state ('person' or
'unknown') and note. A scan is *scored* when its reference is known and the person is in
front (within FRONT_BEARING_RAD of the front, FRONT_MIN_M..FRONT_MAX_M away); in a scored
scan the tracker is *right* when it reports a person within HIT_M of the reference, *wrong*
when it reports one further away, and neither when it reports nobody.

The scoring is pure (plain rows in, a PersonScore out). read_run() reads a recording with
rosbag (imported only there) into what the tracker needs, the way bag_report does: every
/scan with the robot's latest accepted /odom pose (perception.odometry.OdomSourceFilter
drops another robot's odometry) and the laser's mounting from /tf.

    ref = read_reference('labels/person_follow_2017-02-04.person.csv')
    frames = read_run('person_follow_2017-02-04.bag')
    score = score_run(run_tracker(frames), ref)
    print(format_score(score, 'person_follow_2017-02-04'))

For bag_report's --reference CSV: score_report_rows(analysis.rows, csv_path) -> PersonScore,
and format_score(score, name) -> the lines to print.
"""
import csv
import math
import time
from collections import namedtuple

from warmup_project import neato
from warmup_project.geometry import Pose2D, all_finite, yaw_from_quaternion
from warmup_project.perception.odometry import OdomSourceFilter
from warmup_project.tools import bag_report

HIT_M = 0.3                          # an estimate this near the reference is right
FRONT_BEARING_RAD = math.radians(60.0)  # scored only where the person is within this of
FRONT_MIN_M = 0.3                    # the front and this far...
FRONT_MAX_M = 2.5                    # ...up to this
MATCH_S = 0.02                       # a run's scan and a reference row are the same scan when
                                     # their times differ by at most this (the CSV keeps 0.1 ms;
                                     # the Neato's scans come 0.1 to 0.2 s apart)
PERSON, UNKNOWN = 'person', 'unknown'
SCAN_TOPIC, ODOM_TOPIC, TF_TOPIC = '/scan', '/odom', '/tf'

ReferenceRow = namedtuple('ReferenceRow', 't xy state note')
ReferenceRow.__doc__ = """One scan's reference: time (s), (x, y) in base_link or None, state,
note."""

Frame = namedtuple('Frame', 't xy pose')
Frame.__doc__ = """One scan for the tracker: time (s since the bag's first message), its (N, 2)
points in base_link, and the robot's odom Pose2D then (None before the first odometry)."""


class PersonScore(namedtuple('PersonScore', 'scored right wrong silent unmatched')):
    """Counts over the scored scans: right, wrong, silent (no person reported); unmatched:
    scored reference rows with no scan of the run at their time."""
    __slots__ = ()

    @property
    def right_share(self):
        return self.right / self.scored if self.scored else 0.0

    @property
    def wrong_share(self):
        return self.wrong / self.scored if self.scored else 0.0


def read_reference(path):
    """The rows of a reference CSV, in time order."""
    rows = []
    with open(path, newline='') as f:
        for r in csv.DictReader(f):
            known = r.get('state') == PERSON and r.get('x_m') and r.get('y_m')
            xy = (float(r['x_m']), float(r['y_m'])) if known else None
            rows.append(ReferenceRow(float(r['t']), xy, PERSON if xy else UNKNOWN,
                                     r.get('note', '')))
    rows.sort(key=lambda row: row.t)
    return rows


def in_front(xy):
    """True for a reference position that is scored: in front, neither too near nor far."""
    r = math.hypot(xy[0], xy[1])
    return FRONT_MIN_M <= r <= FRONT_MAX_M and abs(math.atan2(xy[1], xy[0])) <= FRONT_BEARING_RAD


def _nearest(times, t):
    """Index of the value in sorted times nearest to t (times not empty)."""
    lo, hi = 0, len(times) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    return lo if abs(times[lo] - t) <= abs(times[hi] - t) else hi


def score_run(run, reference, hit_m=HIT_M, match_s=MATCH_S):
    """Score a run: [(t, (x, y) in base_link or None)] (an estimate with .x_m/.y_m will do
    for the pair) against reference rows. Returns a PersonScore."""
    run = sorted(((t, _xy(e)) for t, e in run), key=lambda p: p[0])
    times = [t for t, _ in run]
    scored = right = wrong = silent = unmatched = 0
    for row in reference:
        if row.xy is None or not in_front(row.xy):
            continue
        scored += 1
        if not times:
            unmatched += 1
            silent += 1
            continue
        i = _nearest(times, row.t)
        if abs(times[i] - row.t) > match_s:
            unmatched += 1
            silent += 1
            continue
        est = run[i][1]
        if est is None:
            silent += 1
        elif math.hypot(est[0] - row.xy[0], est[1] - row.xy[1]) <= hit_m:
            right += 1
        else:
            wrong += 1
    return PersonScore(scored, right, wrong, silent, unmatched)


def _xy(estimate):
    if estimate is None:
        return None
    if hasattr(estimate, 'x_m'):
        return (float(estimate.x_m), float(estimate.y_m))
    return (float(estimate[0]), float(estimate[1]))


def score_report_rows(rows, reference_path, **kwargs):
    """Score bag_report's rows (dicts with 't', 'person_x_m', 'person_y_m'; '' for none)
    against the reference CSV at reference_path."""
    run = [(r['t'], None if r['person_x_m'] == '' else (r['person_x_m'], r['person_y_m']))
           for r in rows]
    return score_run(run, read_reference(reference_path), **kwargs)


def format_score(score, name):
    """The figures in two lines, as bag_report prints them."""
    return '\n'.join([
        'person reference %s: %d scans scored (known, within %.0f deg and %.1f to %.1f m)'
        % (name, score.scored, math.degrees(FRONT_BEARING_RAD), FRONT_MIN_M, FRONT_MAX_M),
        '  right %.1f %%, wrong %.1f %%, silent %.1f %% (within %.2f m of the reference)%s'
        % (100.0 * score.right_share, 100.0 * score.wrong_share,
           100.0 * score.silent / score.scored if score.scored else 0.0, HIT_M,
           '; %d scored rows had no scan' % score.unmatched if score.unmatched else ''),
    ])


# --- the recording ------------------------------------------------------------------------

def read_run(path, scan_topic=SCAN_TOPIC):
    """[Frame] of a recording: each scan with the latest accepted odometry pose (record times,
    as bag_report pairs them), the laser's mounting from /tf. Needs rosbag."""
    import rosbag
    frames, pose, laser_pose = [], None, neato.LASER_POSE
    odom = OdomSourceFilter()
    with rosbag.Bag(path) as bag:
        start = bag.get_start_time()
        for topic, msg, stamp in bag.read_messages(topics=[scan_topic, ODOM_TOPIC, TF_TOPIC]):
            t = stamp.to_sec() - start
            if topic == ODOM_TOPIC:
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                raw = Pose2D(p.x, p.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))
                if all_finite(*raw) and odom.accept(t, raw, msg.child_frame_id,
                                                    msg.header.frame_id):
                    pose = raw
            elif topic == TF_TOPIC:
                laser_pose = _laser_pose(msg, laser_pose)
            else:
                try:
                    scan = neato.scan_from_msg(msg, laser_pose)
                except (neato.ScanError, ValueError, TypeError):
                    continue
                frames.append(Frame(t, scan.xy, pose))
    return frames


def _laser_pose(msg, current):
    return bag_report.laser_pose_from_tf(msg, current)


def run_tracker(frames, tracker=None, step_times=None):
    """[(t, estimate or None)] of a tracker (a new PersonTracker by default) over frames; with
    a list for step_times, each update's duration (s, time.perf_counter) is appended."""
    if tracker is None:
        from warmup_project.perception.person import PersonTracker
        tracker = PersonTracker()
    out = []
    for f in frames:
        t0 = time.perf_counter()
        est = tracker.update(f.xy, f.t, f.pose)
        if step_times is not None:
            step_times.append(time.perf_counter() - t0)
        out.append((f.t, est))
    return out
