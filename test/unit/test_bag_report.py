"""bag_report: its columns on a small bag the test writes, and its summaries on the real ones."""
import csv
import math
import os

import pytest

from warmup_project import neato
from warmup_project.tools import bag_report

rosbag = pytest.importorskip('rosbag')
import rospy  # noqa: E402  (rospy.Time only; no master)
from nav_msgs.msg import Odometry  # noqa: E402
from sensor_msgs.msg import LaserScan  # noqa: E402
from std_msgs.msg import Int8MultiArray  # noqa: E402

WALL_RIGHT_M = 0.6      # a wall along the robot's right side
PERSON = (1.0, 0.2)     # a pair of legs ahead, in base_link
LEG_R = 0.06
LEG_SEP = 0.25


def synthetic_ranges():
    """Beam i (i degrees CCW from the front, seen from the laser 0.10 m behind centre)."""
    lx = neato.LASER_X_M
    ranges = [0.0] * neato.SCAN_BEAMS
    for i in range(neato.SCAN_BEAMS - 1):
        b = math.radians(i)
        dx, dy = math.cos(b), math.sin(b)
        best = None
        if dy < -1e-6:                              # the wall y = -WALL_RIGHT_M
            d = (-WALL_RIGHT_M) / dy
            if d < 3.0:
                best = d
        for leg_y in (PERSON[1] - LEG_SEP / 2, PERSON[1] + LEG_SEP / 2):
            ox, oy = PERSON[0] - lx, leg_y          # leg centre seen from the laser
            t = ox * dx + oy * dy
            h2 = ox * ox + oy * oy - t * t
            if t > 0 and h2 < LEG_R ** 2:
                d = t - math.sqrt(LEG_R ** 2 - h2)
                best = d if best is None else min(best, d)
        if best is not None and i % 3 == 0:         # two thirds of the beams missing
            ranges[i] = best
    ranges[360] = ranges[0]
    return ranges


def write_bag(path, scans=15, bump_at=(5, 6), bump_type='int8'):
    with rosbag.Bag(path, 'w') as bag:
        for k in range(scans):
            t = rospy.Time.from_sec(100.0 + 0.2 * k)
            scan = LaserScan()
            scan.header.stamp, scan.header.frame_id = t, neato.LASER_FRAME
            scan.angle_min, scan.angle_max = -math.pi, math.pi
            scan.angle_increment = math.pi / 180
            scan.range_min, scan.range_max = 0.02, 5.0
            scan.ranges = synthetic_ranges()
            bump = Int8MultiArray(data=[1 if k in bump_at else 0, 0, 0, 0])
            odom = Odometry()
            odom.header.stamp = t
            odom.pose.pose.orientation.w = 1.0
            bag.write('/odom', odom, t)
            bag.write('/bump', bump, t)
            bag.write('/scan', scan, t)


@pytest.fixture
def report(tmp_path):
    bag = str(tmp_path / 'synthetic.bag')
    write_bag(bag)
    out = tmp_path / 'out'
    assert bag_report.main([bag, '--out', str(out)]) == 0
    with open(out / 'report.csv') as f:
        rows = list(csv.DictReader(f))
    return rows, out


def test_columns_are_exactly_the_documented_ones(report):
    rows, out = report
    assert tuple(rows[0].keys()) == bag_report.COLUMNS
    assert len(rows) == 15
    assert (out / 'report.png').stat().st_size > 1000


def test_time_and_valid_beams(report):
    rows, _ = report
    assert float(rows[0]['t']) == pytest.approx(0.0, abs=1e-3)
    assert float(rows[-1]['t']) == pytest.approx(2.8, abs=1e-3)
    expected = sum(1 for r in synthetic_ranges()[:360] if r > 0)
    assert all(int(r['valid_beams']) == expected for r in rows)


def test_wall_columns(report):
    rows, _ = report
    for r in rows:
        assert r['wall_side'] == 'right'
        assert float(r['wall_distance_m']) == pytest.approx(WALL_RIGHT_M, abs=0.03)
        assert abs(float(r['wall_angle_rad'])) < math.radians(5)


def test_person_columns(report):
    rows, _ = report
    tracked = [r for r in rows if r['person_x_m'] != '']
    assert len(tracked) >= len(rows) - 3          # confirmed after a few scans
    for r in tracked:
        assert float(r['person_x_m']) == pytest.approx(PERSON[0], abs=0.15)
        assert float(r['person_y_m']) == pytest.approx(PERSON[1], abs=0.15)


def test_obstacle_force_points_away_from_the_wall(report):
    rows, _ = report
    for r in rows:
        assert float(r['obstacle_force_y']) > 0.0          # the wall is on the right
        assert math.isfinite(float(r['obstacle_force_x']))


def test_bump_column(report):
    rows, _ = report
    assert [int(r['bump']) for r in rows] == [1 if k in (5, 6) else 0 for k in range(15)]


def test_bad_input_exits_non_zero_with_a_message(tmp_path, capsys):
    assert bag_report.main([str(tmp_path / 'missing.bag')]) == 2
    assert 'no such file' in capsys.readouterr().err
    junk = tmp_path / 'junk.bag'
    junk.write_bytes(b'not a bag at all')
    assert bag_report.main([str(junk)]) == 2
    assert 'cannot read' in capsys.readouterr().err
    empty = tmp_path / 'noscan.bag'
    with rosbag.Bag(str(empty), 'w') as bag:
        bag.write('/bump', Int8MultiArray(data=[0, 0, 0, 0]), rospy.Time.from_sec(1.0))
    assert bag_report.main([str(empty)]) == 2
    assert 'no LaserScan' in capsys.readouterr().err


# --- the real recordings: what ../shared/bags/README.md says they show -----------------

def summary(bag_path, name):
    analysis, _ = bag_report.analyse_bag(bag_path(name))
    return analysis.summary()


@pytest.mark.parametrize('name, side, distance_m', [
    ('wall_follow_right_2017', 'right', 0.46),
    ('wall_follow_left_2018', 'left', 0.87),
])
def test_wall_recordings(bag_path, name, side, distance_m):
    s = summary(bag_path, name)
    assert s['scan_errors'] == 0
    assert s['wall_side'] == side
    assert s['wall_distance_m'] == pytest.approx(distance_m, abs=0.1)


def test_person_follow_recording(bag_path):
    s = summary(bag_path, 'person_follow_2017-02-04')
    assert s['person_share'] >= 0.8
    assert s['person_range_m'] == pytest.approx(1.3, abs=0.2)
    assert abs(s['person_bearing_rad']) < math.radians(60)


@pytest.mark.parametrize('name, presses', [
    ('person_follow_bumps_2018-09-17', 6),
    ('obstacle_avoid_bumps_2018-09-20', 8),
    ('state_machine_bump_estop_2018-09-15', 1),
    ('person_follow_2017-02-04', 0),
    ('drive_square_2017', 0),
])
def test_bump_presses_as_recorded(bag_path, name, presses):
    assert summary(bag_path, name)['bump_presses'] == presses


@pytest.mark.parametrize('name', ['drive_square_2017', 'person_walk_static_robot_2017-01-30',
                                  'static_robot_chair_2017-01-30'])
def test_every_other_recording_completes(bag_path, name, tmp_path):
    assert bag_report.main([bag_path(name), '--out', str(tmp_path)]) == 0
    assert os.path.getsize(tmp_path / 'report.csv') > 0
