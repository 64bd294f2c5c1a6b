"""bag_report: run the project's own perception on every scan of a recording.

    rosbag-free of a master: rosrun warmup_project bag_report BAG [--out DIR]
                                                  [--scan-topic /scan|/stable_scan]

Writes DIR/report.csv (one row per scan, columns COLUMNS), DIR/report.png (the scans'
points with the wall fits and the person track, and the estimates against time) and
prints a summary. The perception is the very code the nodes run: neato.scan_from_msg,
perception.wall.WallFinder, perception.person.PersonTracker, perception.field.PotentialField,
and neato.bump_from_msg for both bump types (neato_node/Bump of the 2017-2018 recordings,
std_msgs/Int8MultiArray of the Noetic robot).
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

from warmup_project import neato
from warmup_project.geometry import Pose2D, yaw_from_quaternion, all_finite
from warmup_project.perception.field import PotentialField
from warmup_project.perception.person import PersonTracker
from warmup_project.perception.wall import LEFT, RIGHT, SIDE_SECTORS, WallFinder

COLUMNS = ('t', 'valid_beams', 'wall_side', 'wall_distance_m', 'wall_angle_rad',
           'person_x_m', 'person_y_m', 'obstacle_force_x', 'obstacle_force_y', 'bump')
SCAN_TOPICS = ('/scan', '/stable_scan')
BUMP_TOPIC, ODOM_TOPIC, TF_TOPIC = '/bump', '/odom', '/tf'
PLOT_EVERY_N_SCANS = 5          # the points panel draws every Nth scan
PLOT_RANGE_M = 3.0              # and only points this near


class ReportError(Exception):
    """A recording that cannot be reported on (missing, unreadable, no scans)."""


def nearest_side_wall(finder, xy):
    """The nearer of the left and right walls (WallEstimate), or None."""
    walls = [w for w in (finder.compute(xy, SIDE_SECTORS[LEFT]),
                         finder.compute(xy, SIDE_SECTORS[RIGHT])) if w is not None]
    if not walls:
        return None
    wall = min(walls, key=lambda w: w.distance_m)
    side = LEFT if wall.foot_xy[1] > 0.0 else RIGHT
    return wall._replace(side=side)


class Analysis(object):
    """Perception over a stream of (time, kind, message); rows come out as dicts."""

    def __init__(self):
        self.walls = WallFinder()
        self.tracker = PersonTracker()
        self.field = PotentialField()
        self.rows = []
        self.points = []          # (t, xy) of some scans, for the plot
        self.wall_lines = []      # (start, end) of the same scans' wall fits
        self.bump = neato.NO_BUMP
        self.bump_presses = 0
        self.pose = None
        self.laser_pose = neato.LASER_POSE
        self.scan_errors = 0

    def on_bump(self, msg):
        try:
            bump = neato.bump_from_msg(msg)
        except ValueError:
            return
        if neato.any_pressed(bump) and not neato.any_pressed(self.bump):
            self.bump_presses += 1
        self.bump = bump

    def on_odom(self, msg):
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
        if all_finite(p.x, p.y, yaw):
            self.pose = Pose2D(p.x, p.y, yaw)

    def on_tf(self, msg):
        for t in msg.transforms:
            if t.child_frame_id.lstrip('/') == neato.LASER_FRAME and \
                    t.header.frame_id.lstrip('/') == neato.BASE_FRAME:
                tr, q = t.transform.translation, t.transform.rotation
                yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
                if all_finite(tr.x, tr.y, yaw):
                    self.laser_pose = (tr.x, tr.y, yaw)

    def on_scan(self, t, msg):
        try:
            scan = neato.scan_from_msg(msg, self.laser_pose)
        except (neato.ScanError, ValueError, TypeError):
            self.scan_errors += 1
            return
        wall = nearest_side_wall(self.walls, scan.xy)
        person = self.tracker.update(scan.xy, t, self.pose)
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
            self.points.append((t, near))
            if wall:
                self.wall_lines.append((wall.start_xy, wall.end_xy))

    def summary(self):
        rows = self.rows
        n = len(rows)
        walls = [r for r in rows if r['wall_side']]
        people = [r for r in rows if r['person_x_m'] != '']
        sides = [r['wall_side'] for r in walls]
        s = {'scans': n, 'scan_errors': self.scan_errors,
             'wall_share': len(walls) / n if n else 0.0,
             'person_share': len(people) / n if n else 0.0,
             'wall_side': max(set(sides), key=sides.count) if sides else '',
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
    if wanted:
        if wanted not in topics:
            raise ReportError('the bag has no %s topic (it has: %s)'
                              % (wanted, ', '.join(sorted(topics)) or 'none'))
        return wanted
    for name in SCAN_TOPICS:
        if topics.get(name) == 'sensor_msgs/LaserScan':
            return name
    raise ReportError('the bag has no LaserScan topic %s' % ' or '.join(SCAN_TOPICS))


def analyse_bag(path, scan_topic=None):
    """Read the recording and run the perception; returns (Analysis, scan topic used)."""
    import rosbag
    if not os.path.isfile(path):
        raise ReportError('no such file: %s' % path)
    try:
        bag = rosbag.Bag(path)
    except Exception as err:   # rosbag raises several types for a broken file
        raise ReportError('cannot read %s as a ROS bag: %s' % (path, err))
    with bag:
        info = bag.get_type_and_topic_info().topics
        topics = {name: t.msg_type for name, t in info.items()}
        scan_topic = choose_scan_topic(topics, scan_topic)
        start = bag.get_start_time()
        a = Analysis()
        for topic, msg, stamp in bag.read_messages(
                topics=[scan_topic, BUMP_TOPIC, ODOM_TOPIC, TF_TOPIC]):
            if topic == scan_topic:
                a.on_scan(stamp.to_sec() - start, msg)
            elif topic == BUMP_TOPIC:
                a.on_bump(msg)
            elif topic == ODOM_TOPIC:
                a.on_odom(msg)
            elif topic == TF_TOPIC:
                a.on_tf(msg)
    return a, scan_topic


def write_csv(rows, path):
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: ('%.4f' % v if isinstance(v, float) else v) for k, v in r.items()})


def draw(analysis, path, title):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (ax, ts) = plt.subplots(1, 2, figsize=(13, 6))
    for t, xy in analysis.points:
        ax.plot(xy[:, 0], xy[:, 1], '.', color='0.6', markersize=2)
    for start, end in analysis.wall_lines:
        ax.plot([start[0], end[0]], [start[1], end[1]], color='tab:cyan', linewidth=1)
    people = [(r['person_x_m'], r['person_y_m']) for r in analysis.rows if r['person_x_m'] != '']
    if people:
        p = np.array(people)
        ax.plot(p[:, 0], p[:, 1], '.', color='tab:green', markersize=4, label='person track')
    ax.plot([0], [0], 'k^', markersize=10, label='robot (base_link)')
    ax.set_aspect('equal')
    ax.set_xlim(-PLOT_RANGE_M, PLOT_RANGE_M)
    ax.set_ylim(-PLOT_RANGE_M, PLOT_RANGE_M)
    ax.set_xlabel('x forward (m)')
    ax.set_ylabel('y left (m)')
    ax.set_title('scan points (grey), wall fits (cyan), person (green)')
    ax.legend(loc='lower left', fontsize='small')
    rows = analysis.rows
    t = [r['t'] for r in rows]

    def series(key):
        return [r[key] if r[key] != '' else np.nan for r in rows]
    ts.plot(t, series('wall_distance_m'), label='wall distance (m)', color='tab:cyan')
    ts.plot(t, [math.hypot(r['person_x_m'], r['person_y_m']) if r['person_x_m'] != ''
                else np.nan for r in rows], label='person range (m)', color='tab:green')
    ts.plot(t, [r['valid_beams'] / 100.0 for r in rows], label='valid beams / 100',
            color='0.5', linewidth=0.8)
    bumps = [r['t'] for r in rows if r['bump']]
    if bumps:
        ts.plot(bumps, [0.05] * len(bumps), 'rv', label='bump pressed')
    ts.set_xlabel('t since the start of the bag (s)')
    ts.set_title('estimates against time')
    ts.grid(True, alpha=0.3)
    ts.legend(loc='upper right', fontsize='small')
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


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
    parser.add_argument('--out', default='.', help='folder for report.csv and report.png')
    parser.add_argument('--scan-topic', choices=SCAN_TOPICS, default=None,
                        help='default: /scan if the bag has it, else /stable_scan')
    args = parser.parse_args(argv)
    try:
        analysis, topic = analyse_bag(args.bag, args.scan_topic)
    except ReportError as err:
        print('bag_report: %s' % err, file=sys.stderr)
        return 2
    if not analysis.rows:
        print('bag_report: %s has no usable scans on %s' % (args.bag, topic), file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    write_csv(analysis.rows, os.path.join(args.out, 'report.csv'))
    name = os.path.basename(args.bag)
    draw(analysis, os.path.join(args.out, 'report.png'), '%s (%s)' % (name, topic))
    print(format_summary(analysis.summary(), name))
    return 0


if __name__ == '__main__':
    sys.exit(main())
