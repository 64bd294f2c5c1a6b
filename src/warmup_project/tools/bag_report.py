"""bag_report: run the project's own perception on every scan of a recording.

    rosbag-free of a master: rosrun warmup_project bag_report BAG [--out DIR]
                                                  [--scan-topic TOPIC]

Writes DIR/report.csv (one row per scan, columns COLUMNS), DIR/report.png (bag_report_plot:
the occupancy map of the recording as obstacle_avoid's planner builds it, with the scans'
points in odom, the robot's path, the wall fits by side and the person track by time; the
estimates against time; the summary) and prints the summary. DIR
is checked before the bag is read, and the two files are written to a temporary folder
inside DIR and moved into place together: a run that fails leaves the previous report whole
(or none). Any error, of the bag or of DIR, is one line on stderr and exit status 2.

The perception is the very code the nodes run: neato.scan_from_msg,
perception.wall.WallFinder, perception.person.PersonTracker, perception.field.PotentialField,
perception.occupancy.LocalGrid (every scan, as seen from the odometry pose of the moment; a
window of MAP_SIZE_M square, centred at the first pose, that moves only when the robot nears
its edge), and neato.bump_from_msg for both bump types (neato_node/Bump of the 2017-2018
recordings, std_msgs/Int8MultiArray of the Noetic robot).
"""
import argparse
import csv
import math
from collections import Counter
import os
import shutil
import sys
import tempfile

import numpy as np

from warmup_project import neato
from warmup_project.geometry import Pose2D, all_finite, yaw_from_quaternion
from warmup_project.perception.field import PotentialField
from warmup_project.perception.occupancy import LocalGrid
from warmup_project.perception.odometry import OdomSourceFilter
from warmup_project.perception.person import PersonTracker
from warmup_project.perception.wall import LEFT, RIGHT, SIDE_SECTORS, WallFinder
from warmup_project.tools.bag_report_plot import PLOT_EVERY_N_SCANS, PLOT_RANGE_M, draw

COLUMNS = ('t', 'valid_beams', 'wall_side', 'wall_distance_m', 'wall_angle_rad',
           'person_x_m', 'person_y_m', 'obstacle_force_x', 'obstacle_force_y', 'bump')
SCAN_TOPICS = ('/scan', '/stable_scan')
LASER_SCAN_TYPE = 'sensor_msgs/LaserScan'
BUMP_TOPIC, ODOM_TOPIC, TF_TOPIC, TF_STATIC_TOPIC = '/bump', '/odom', '/tf', '/tf_static'
REPORT_FILES = ('report.csv', 'report.png')
MAP_SIZE_M = 20.0               # the recording's occupancy map: this square, 0.05 m cells
MAP_EDGE_M = 2.0                # ... moved only when the robot comes this near its edge


class ReportError(Exception):
    """A recording that cannot be reported on (missing, unreadable, damaged, no scans)."""


class OutputError(ReportError):
    """The report cannot be written where it was asked for; the message names the path."""

    def __init__(self, path, why):
        ReportError.__init__(self, 'cannot write the report to %s: %s' % (path, why))


def nearest_side_wall(finder, xy):
    """The nearer of the left and right walls (WallEstimate), or None."""
    walls = [w for w in (finder.compute(xy, SIDE_SECTORS[LEFT]),
                         finder.compute(xy, SIDE_SECTORS[RIGHT])) if w is not None]
    if not walls:
        return None
    wall = min(walls, key=lambda w: w.distance_m)
    side = LEFT if wall.foot_xy[1] > 0.0 else RIGHT
    return wall._replace(side=side)


def laser_pose_from_tf(msg, current):
    """The laser's mount (x, y, yaw) in base_link from a tf2_msgs/TFMessage (/tf or
    /tf_static), or current when the message does not carry a usable one."""
    for t in msg.transforms:
        if t.child_frame_id.lstrip('/') == neato.LASER_FRAME and \
                t.header.frame_id.lstrip('/') == neato.BASE_FRAME:
            tr, q = t.transform.translation, t.transform.rotation
            yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
            if all_finite(tr.x, tr.y, yaw):
                return (tr.x, tr.y, yaw)
    return current


class Analysis(object):
    """Perception over a stream of (time, kind, message); rows come out as dicts."""

    def __init__(self):
        self.walls = WallFinder()
        self.tracker = PersonTracker()
        self.field = PotentialField()
        self.rows = []
        # for the plot, all in base_link with the odometry pose of the moment (None before
        # the first /odom): every Nth scan's near points, and the same scans' wall fits
        self.points = []          # (t, pose, xy)
        self.wall_lines = []      # (pose, side, start, end)
        self.path = []            # (t, pose) at every scan that had a pose
        self.people = []          # (t, pose, (x, y)) at every scan with a person estimate
        self.bump = neato.NO_BUMP
        self.bump_presses = 0
        self.pose = None
        self.laser_pose = neato.LASER_POSE
        self.scan_errors = 0
        self.map = None           # LocalGrid, from the first scan with a pose
        self.odom_source = OdomSourceFilter()

    def on_bump(self, msg):
        try:
            bump = neato.bump_from_msg(msg)
        except ValueError:
            return
        if neato.any_pressed(bump) and not neato.any_pressed(self.bump):
            self.bump_presses += 1
        self.bump = bump

    def on_odom(self, msg, t=None):
        """The robot's pose, from its own /odom only: a second robot's on the same topic (some
        recordings carry one) is dropped by perception.odometry.OdomSourceFilter, as the
        controllers drop it. t: the bag time of the message (its stamp when None)."""
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
        if t is None:
            t = msg.header.stamp.to_sec()
        if all_finite(p.x, p.y, yaw) and self.odom_source.accept(
                t, (p.x, p.y, yaw), msg.child_frame_id, msg.header.frame_id):
            self.pose = Pose2D(p.x, p.y, yaw)

    def on_tf(self, msg):
        self.laser_pose = laser_pose_from_tf(msg, self.laser_pose)

    def on_scan(self, t, msg):
        try:
            scan = neato.scan_from_msg(msg, self.laser_pose)
        except (neato.ScanError, ValueError, TypeError):
            self.scan_errors += 1
            return
        wall = nearest_side_wall(self.walls, scan.xy)
        person = self.tracker.update(scan.xy, t, self.pose)
        if self.pose is not None:
            self.path.append((t, self.pose))
            if self.map is None:
                self.map = LocalGrid(size_m=MAP_SIZE_M, centre_xy=self.pose,
                                     recentre_margin_m=MAP_SIZE_M / 2.0 - MAP_EDGE_M)
            self.map.update(self.pose, self.laser_pose, msg.ranges, msg.angle_min,
                            msg.angle_increment, msg.range_max, msg.range_min)
        if person:
            self.people.append((t, self.pose, (person.x_m, person.y_m)))
        force = self.field.repulsive(scan.xy)
        self.rows.append({
            't': t, 'valid_beams': len(scan),
            'wall_side': wall.side if wall else '',
            'wall_distance_m': wall.distance_m if wall else '',
            'wall_angle_rad': wall.angle_rad if wall else '',
            'person_x_m': person.x_m if person else '',
            'person_y_m': person.y_m if person else '',
            'obstacle_force_x': float(force[0]), 'obstacle_force_y': float(force[1]),
            'bump': int(neato.any_pressed(self.bump)),
        })
        if len(self.rows) % PLOT_EVERY_N_SCANS == 1:
            near = scan.xy[scan.range_m <= PLOT_RANGE_M]
            self.points.append((t, self.pose, near))
            if wall:
                self.wall_lines.append((self.pose, wall.side, wall.start_xy, wall.end_xy))

    def summary(self):
        rows = self.rows
        n = len(rows)
        walls = [r for r in rows if r['wall_side']]
        people = [r for r in rows if r['person_x_m'] != '']
        sides = [r['wall_side'] for r in walls]
        s = {'scans': n, 'scan_errors': self.scan_errors,
             'wall_share': len(walls) / n if n else 0.0,
             'person_share': len(people) / n if n else 0.0,
             # the commonest side; a tie goes to the side seen first (not to the order of a
             # set, which changes from run to run with Python's string hashing)
             'wall_side': Counter(sides).most_common(1)[0][0] if sides else '',
             'wall_distance_m': float(np.median([r['wall_distance_m'] for r in walls]))
             if walls else None,
             'person_range_m': float(np.median([math.hypot(r['person_x_m'], r['person_y_m'])
                                                for r in people])) if people else None,
             'person_bearing_rad': float(np.median([math.atan2(r['person_y_m'], r['person_x_m'])
                                                    for r in people])) if people else None,
             'bump_presses': self.bump_presses}
        side_wall = [r['wall_distance_m'] for r in walls if r['wall_side'] == s['wall_side']]
        if side_wall:
            s['wall_distance_m'] = float(np.median(side_wall))
        return s


def choose_scan_topic(topics, wanted=None):
    """The scan topic to read: wanted (any name, if it holds LaserScans), else /scan or
    /stable_scan, else the bag's only LaserScan topic. topics: name -> message type."""
    if wanted:
        if wanted not in topics:
            raise ReportError('the bag has no %s topic (it has: %s)'
                              % (wanted, ', '.join(sorted(topics)) or 'none'))
        if topics[wanted] != LASER_SCAN_TYPE:
            raise ReportError('%s holds %s, not %s' % (wanted, topics[wanted], LASER_SCAN_TYPE))
        return wanted
    for name in SCAN_TOPICS:
        if topics.get(name) == LASER_SCAN_TYPE:
            return name
    scans = sorted(name for name, kind in topics.items() if kind == LASER_SCAN_TYPE)
    if len(scans) == 1:
        return scans[0]
    raise ReportError('the bag has no LaserScan topic %s%s' % (
        ' or '.join(SCAN_TOPICS), ' (it has %s: choose one with --scan-topic)'
        % ', '.join(scans) if scans else ''))


def analyse_bag(path, scan_topic=None):
    """Read the recording and run the perception; returns (Analysis, scan topic used).

    Raises ReportError (one line) for a missing, unreadable or damaged bag or one without
    scans. The laser's mounting comes from /tf_static (read first) and /tf."""
    import rosbag
    if not os.path.isfile(path):
        raise ReportError('no such file: %s' % path)
    try:
        bag = rosbag.Bag(path)
    except Exception as err:   # rosbag raises several types for a broken file
        raise ReportError('cannot read %s as a ROS bag: %s' % (path, one_line(err)))
    with bag:
        info = bag.get_type_and_topic_info().topics
        topics = {name: t.msg_type for name, t in info.items()}
        scan_topic = choose_scan_topic(topics, scan_topic)
        start, end = bag.get_start_time(), bag.get_end_time()
        a = Analysis()
        if TF_STATIC_TOPIC in topics:    # latched, so maybe recorded after the first scans
            for _, msg, _ in read_or_fail(bag, [TF_STATIC_TOPIC], path, start, end):
                a.on_tf(msg)
        wanted = [scan_topic, BUMP_TOPIC, ODOM_TOPIC, TF_TOPIC, TF_STATIC_TOPIC]
        for topic, msg, stamp in read_or_fail(bag, wanted, path, start, end):
            if topic == scan_topic:
                a.on_scan(stamp.to_sec() - start, msg)
            elif topic == BUMP_TOPIC:
                a.on_bump(msg)
            elif topic == ODOM_TOPIC:
                a.on_odom(msg, stamp.to_sec() - start)
            else:
                a.on_tf(msg)
    return a, scan_topic


def read_or_fail(bag, topics, path, start, end):
    """bag.read_messages(topics), but a record that cannot be read (a bag damaged in the
    middle: its index intact, its data not) is a ReportError saying how far it got."""
    total = sum(bag.get_message_count(t) for t in topics)
    count, last = 0, None
    messages = bag.read_messages(topics=topics)
    while True:
        try:
            topic, msg, stamp = next(messages)
        except StopIteration:
            return
        except Exception as err:   # ROSBagFormatException, struct.error, genpy's, ...
            at = 'before the first message' if last is None else \
                'after %d of its %d messages (%.1f s of its %.1f s)' % (
                    count, total, last - start, end - start)
            raise ReportError('%s is damaged: reading stopped %s: %s'
                              % (path, at, one_line(err)))
        count, last = count + 1, stamp.to_sec()
        yield topic, msg, stamp


def one_line(err):
    """An exception as one line of text: its type when it has no message."""
    text = ' '.join(str(err).split())
    return text or type(err).__name__


# --- the output folder --------------------------------------------------------------------

def check_output_dir(out):
    """Raise OutputError unless the report can be written to the folder out (created by
    write_report if missing; its parent must exist). Nothing is left behind."""
    path = os.path.abspath(out)
    if os.path.exists(path):
        if not os.path.isdir(path):
            raise OutputError(path, 'it is a file, not a folder')
        probe_in = path
    else:
        parent = os.path.dirname(path)
        if not os.path.exists(parent):
            raise OutputError(path, 'its parent folder %s does not exist' % parent)
        if not os.path.isdir(parent):
            raise OutputError(path, 'its parent %s is a file, not a folder' % parent)
        probe_in = parent
    for name in REPORT_FILES:
        if os.path.isdir(os.path.join(path, name)):
            raise OutputError(path, '%s in it is a folder' % name)
    try:   # the one sure test of writability: os.access says yes to root on a read-only mount
        probe = tempfile.mkdtemp(prefix='.bag_report-', dir=probe_in)
        with open(os.path.join(probe, 'probe'), 'w') as f:
            f.write('x')
        shutil.rmtree(probe)
    except OSError as err:
        where = 'the folder' if probe_in == path else 'its parent folder %s' % probe_in
        raise OutputError(path, '%s is not writable (%s)' % (where, err.strerror or err))


def write_report(out, write_files):
    """write_files(folder) writes REPORT_FILES into a temporary folder inside out; then they
    replace the old ones. Any OSError leaves the old report as it was (or no report) and
    becomes an OutputError."""
    path = os.path.abspath(out)
    made = False
    tmp = None
    try:
        if not os.path.isdir(path):
            os.mkdir(path)
            made = True
        tmp = tempfile.mkdtemp(prefix='.bag_report-', dir=path)
        write_files(tmp)
        replace_all(tmp, path)
    except OSError as err:
        if made:
            shutil.rmtree(path, ignore_errors=True)
        why = err.strerror or one_line(err)
        if getattr(err, 'filename', None):
            why = '%s: %s' % (why, err.filename)
        raise OutputError(path, why)
    finally:
        if tmp and os.path.isdir(tmp):
            shutil.rmtree(tmp, ignore_errors=True)


def replace_all(tmp, path):
    """Move REPORT_FILES from tmp to path, all or none: each old file is first linked (or
    copied) into tmp, and put back if a later move fails."""
    old = {}
    for name in REPORT_FILES:
        target = os.path.join(path, name)
        if os.path.lexists(target):
            keep = os.path.join(tmp, 'old-' + name)
            try:
                os.link(target, keep)
            except OSError:
                shutil.copy2(target, keep)
            old[name] = keep
    moved = []
    try:
        for name in REPORT_FILES:
            os.replace(os.path.join(tmp, name), os.path.join(path, name))
            moved.append(name)
    except OSError:
        for name in moved:
            target = os.path.join(path, name)
            if name in old:
                os.replace(old[name], target)
            else:
                os.remove(target)
        raise


def write_csv(rows, path):
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: ('%.4f' % v if isinstance(v, float) else v) for k, v in r.items()})



def format_summary(s, name):
    def num(v, fmt):
        return 'none' if v is None else fmt % v
    return '\n'.join([
        'bag_report %s: %d scans (%d refused)' % (name, s['scans'], s['scan_errors']),
        '  wall in %.0f %% of scans; side %s; median distance %s m'
        % (100 * s['wall_share'], s['wall_side'] or 'none', num(s['wall_distance_m'], '%.2f')),
        '  person in %.0f %% of scans; median range %s m, bearing %s deg'
        % (100 * s['person_share'], num(s['person_range_m'], '%.2f'),
           num(s['person_bearing_rad'] and math.degrees(s['person_bearing_rad']), '%.0f')),
        '  bump presses: %d' % s['bump_presses'],
    ])


def main(argv=None):
    parser = argparse.ArgumentParser(description='Run the perception on every scan of a bag.')
    parser.add_argument('bag')
    parser.add_argument('--out', default='.', help='folder for report.csv and report.png '
                        '(created if missing; its parent must exist)')
    parser.add_argument('--scan-topic', default=None,
                        help='a LaserScan topic; default: /scan if the bag has it, else '
                             '/stable_scan, else its only LaserScan topic')
    parser.add_argument('--reference', default=None, metavar='CSV',
                        help="a person reference (../shared/bags/labels/*.person.csv): print "
                             "how often the tracker's person is right and wrong against it")
    args = parser.parse_args(argv)
    try:
        check_output_dir(args.out)          # before the bag: a bad --out costs no wait
        if args.reference is not None and not os.path.isfile(args.reference):
            raise ReportError('--reference %s: no such file' % args.reference)
        analysis, topic = analyse_bag(args.bag, args.scan_topic)
        if not analysis.rows:
            raise ReportError('%s has no usable scans on %s' % (args.bag, topic))
        name = os.path.basename(args.bag)
        text = format_summary(analysis.summary(), name)

        def write_files(folder):
            write_csv(analysis.rows, os.path.join(folder, 'report.csv'))
            draw(analysis, os.path.join(folder, 'report.png'), '%s (%s)' % (name, topic),
                 text)
        write_report(args.out, write_files)
        if args.reference is not None:
            from warmup_project.tools import person_reference
            try:
                score = person_reference.score_report_rows(analysis.rows, args.reference)
            except (ValueError, KeyError, OSError) as err:
                raise ReportError('--reference %s: not a person reference: %s'
                                  % (args.reference, err))
            text += '\n' + person_reference.format_score(score, name)
    except ReportError as err:
        print('bag_report: %s' % err, file=sys.stderr)
        return 2
    print(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
