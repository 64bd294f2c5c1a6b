"""bag_report: its columns on a small bag the test writes, and its summaries on the real ones;
its errors (a bad --out, a damaged bag) as one line and exit 2, and a failed run that leaves
the previous report whole."""
import csv
import errno
import math
import os
import shutil

import pytest

from warmup_project import neato
from warmup_project.tools import bag_report, bag_report_plot

rosbag = pytest.importorskip('rosbag')
import rospy  # noqa: E402  (rospy.Time only; no master)
from nav_msgs.msg import Odometry  # noqa: E402
from sensor_msgs.msg import LaserScan  # noqa: E402
from std_msgs.msg import Int8MultiArray  # noqa: E402
from geometry_msgs.msg import TransformStamped  # noqa: E402
from tf2_msgs.msg import TFMessage  # noqa: E402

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


def laser_transform(x_m, yaw_rad, t):
    """The base_link -> base_laser_link transform of a /tf or /tf_static message."""
    tf = TransformStamped()
    tf.header.stamp, tf.header.frame_id = t, neato.BASE_FRAME
    tf.child_frame_id = neato.LASER_FRAME
    tf.transform.translation.x = x_m
    tf.transform.rotation.z, tf.transform.rotation.w = math.sin(yaw_rad / 2), math.cos(yaw_rad / 2)
    return TFMessage(transforms=[tf])


def write_bag(path, scans=15, bump_at=(5, 6), bump_type='int8', tf_static=None,
              scan_topic='/scan'):
    with rosbag.Bag(path, 'w') as bag:
        for k in range(scans):
            t = rospy.Time.from_sec(100.0 + 0.2 * k)
            if tf_static is not None and k == 3:     # latched: recorded a little late
                bag.write('/tf_static', tf_static, t)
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
            bag.write(scan_topic, scan, t)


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


def test_laser_mounting_is_read_from_tf_static(tmp_path):
    """A laser mounted facing forward (yaw 0, not the Neato's pi) given on /tf_static only:
    the wall is then seen on the left, the first scans included (/tf_static is read first)."""
    bag = str(tmp_path / 'static.bag')
    write_bag(bag, tf_static=laser_transform(neato.LASER_X_M, 0.0, rospy.Time.from_sec(100.6)))
    analysis, _ = bag_report.analyse_bag(bag)
    assert analysis.laser_pose == pytest.approx((neato.LASER_X_M, 0.0, 0.0), abs=1e-9)
    assert [r['wall_side'] for r in analysis.rows] == ['left'] * 15
    default, _ = bag_report.analyse_bag(write_default(tmp_path))
    assert [r['wall_side'] for r in default.rows] == ['right'] * 15


def test_a_scan_on_another_topic_is_found_or_named(tmp_path, capsys):
    """A recording whose scans are on /neato/scan: its only LaserScan topic is read, and
    --scan-topic takes any name; a topic that holds no LaserScan is one line, exit 2."""
    bag = str(tmp_path / 'renamed.bag')
    write_bag(bag, scan_topic='/neato/scan')
    assert bag_report.main([bag, '--out', str(tmp_path / 'a')]) == 0
    assert bag_report.main([bag, '--out', str(tmp_path / 'b'), '--scan-topic', '/neato/scan']) == 0
    capsys.readouterr()
    assert bag_report.main([bag, '--out', str(tmp_path / 'c'), '--scan-topic', '/odom']) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and 'nav_msgs/Odometry, not sensor_msgs/LaserScan' in err[0], err


def write_default(tmp_path):
    bag = str(tmp_path / 'default.bag')
    write_bag(bag)
    return bag


# --- errors of the output side: one line naming the path and why, exit 2, nothing half-made

def run_main(capsys, *args):
    """(exit status, stderr lines) of bag_report.main(args)."""
    rc = bag_report.main([str(a) for a in args])
    err = capsys.readouterr().err
    return rc, err.splitlines()


def assert_one_line_error(rc, lines, path, why):
    assert rc == 2
    assert len(lines) == 1, lines
    assert lines[0].startswith('bag_report: cannot write the report to %s: ' % path), lines
    assert why in lines[0], lines


@pytest.fixture
def small_bag(tmp_path):
    return write_default(tmp_path)


def unwritable_folder(tmp_path):
    """A folder nobody may write into: a mode 0555 one, or /sys for root (whom modes do not
    stop); None where neither holds (then the test is skipped)."""
    if os.geteuid() != 0:
        folder = tmp_path / 'read_only'
        folder.mkdir()
        folder.chmod(0o555)
        return str(folder)
    if os.path.isdir('/sys'):
        try:
            os.mkdir('/sys/warmup_project_probe')
        except OSError:
            return '/sys'
        os.rmdir('/sys/warmup_project_probe')
    return None


def test_out_is_a_file(tmp_path, small_bag, capsys):
    out = tmp_path / 'a_file'
    out.write_text('not a folder')
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'is a file, not a folder')
    assert out.read_text() == 'not a folder'


def test_out_under_a_missing_parent(tmp_path, small_bag, capsys):
    out = tmp_path / 'missing' / 'out'
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'parent folder %s does not exist' % out.parent)
    assert not out.parent.exists()


def test_out_under_a_file(tmp_path, small_bag, capsys):
    parent = tmp_path / 'a_file'
    parent.write_text('x')
    out = parent / 'out'
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'its parent %s is a file, not a folder' % parent)


def test_out_not_writable(tmp_path, small_bag, capsys):
    folder = unwritable_folder(tmp_path)
    if folder is None:
        pytest.skip('no folder here refuses writing to this user')
    rc, lines = run_main(capsys, small_bag, '--out', folder)
    assert_one_line_error(rc, lines, folder, 'the folder is not writable')


def test_out_under_a_read_only_parent(tmp_path, small_bag, capsys):
    folder = unwritable_folder(tmp_path)
    if folder is None:
        pytest.skip('no folder here refuses writing to this user')
    out = os.path.join(folder, 'warmup_report')
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'its parent folder %s is not writable' % folder)
    assert not os.path.exists(out)


def test_out_is_checked_before_the_bag_is_read(tmp_path, monkeypatch, capsys):
    def must_not_run(*args, **kwargs):
        raise AssertionError('the bag was read before the output folder was checked')
    monkeypatch.setattr(bag_report, 'analyse_bag', must_not_run)
    out = tmp_path / 'missing' / 'out'
    rc, lines = run_main(capsys, tmp_path / 'no_such.bag', '--out', out)
    assert_one_line_error(rc, lines, out, 'does not exist')


def previous_report(out):
    out.mkdir()
    (out / 'report.csv').write_text('old csv')
    (out / 'report.png').write_bytes(b'old png')
    (out / 'notes.txt').write_text('mine')


def assert_previous_report(out):
    assert (out / 'report.csv').read_text() == 'old csv'
    assert (out / 'report.png').read_bytes() == b'old png'
    assert (out / 'notes.txt').read_text() == 'mine'
    assert sorted(p.name for p in out.iterdir()) == ['notes.txt', 'report.csv', 'report.png']


def test_a_failed_write_leaves_the_old_report_whole(tmp_path, small_bag, monkeypatch, capsys):
    """The CSV written, then the picture fails (a full disk): the old pair stays, no
    temporary folder is left, and the error is one line."""
    out = tmp_path / 'out'
    previous_report(out)

    def disk_full(analysis, path, title, text=''):
        with open(path, 'wb') as f:
            f.write(b'half a png')
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), path)
    monkeypatch.setattr(bag_report, 'draw', disk_full)
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'No space left on device')
    assert_previous_report(out)


def test_a_failed_move_puts_the_old_report_back(tmp_path, small_bag, monkeypatch, capsys):
    """The new CSV already in place when moving the picture fails: the old CSV comes back."""
    out = tmp_path / 'out'
    previous_report(out)
    real_replace = os.replace
    calls = []

    def replace(src, dst):
        calls.append(dst)
        if str(dst).endswith('report.png') and os.path.basename(str(src)) == 'report.png':
            raise OSError(errno.EIO, os.strerror(errno.EIO), dst)
        return real_replace(src, dst)
    monkeypatch.setattr(bag_report.os, 'replace', replace)
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'Input/output error')
    assert any(str(c).endswith('report.csv') for c in calls)
    assert_previous_report(out)


def test_a_failed_first_report_leaves_no_folder(tmp_path, small_bag, monkeypatch, capsys):
    out = tmp_path / 'new_out'

    def fails(analysis, path, title, text=''):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), path)
    monkeypatch.setattr(bag_report, 'draw', fails)
    rc, lines = run_main(capsys, small_bag, '--out', out)
    assert_one_line_error(rc, lines, out, 'No space left on device')
    assert not out.exists()


def test_a_good_run_replaces_the_old_report(tmp_path, small_bag, capsys):
    out = tmp_path / 'out'
    previous_report(out)
    rc, _ = run_main(capsys, small_bag, '--out', out)
    assert rc == 0
    assert (out / 'report.csv').read_text().startswith(','.join(bag_report.COLUMNS))
    assert (out / 'report.png').read_bytes()[:4] == b'\x89PNG'
    assert sorted(p.name for p in out.iterdir()) == ['notes.txt', 'report.csv', 'report.png']


# --- a bag damaged in the middle: its index intact, 64 KiB of its data zeroed ----------

def zero_the_middle(path, size=64 * 1024):
    n = os.path.getsize(path)
    assert n > 3 * size, 'the bag is too small to damage in the middle'
    with open(path, 'r+b') as f:
        f.seek(n // 2 - size // 2)
        f.write(b'\0' * size)


def assert_damaged(rc, lines, path):
    assert rc == 2
    assert len(lines) == 1, lines
    assert lines[0].startswith('bag_report: %s is damaged: reading stopped after ' % path)
    assert ' of its ' in lines[0] and ' s of its ' in lines[0]


def test_a_synthetic_bag_damaged_mid_read(tmp_path, capsys):
    bag = str(tmp_path / 'damaged.bag')
    write_bag(bag, scans=300)
    zero_the_middle(bag)
    rc, lines = run_main(capsys, bag, '--out', tmp_path / 'out')
    assert_damaged(rc, lines, bag)
    assert not (tmp_path / 'out').exists()


def test_a_recording_damaged_mid_read(bag_path, tmp_path, capsys):
    bag = str(tmp_path / 'wall_follow_right_2017.bag')
    shutil.copyfile(bag_path('wall_follow_right_2017'), bag)
    zero_the_middle(bag)
    out = tmp_path / 'out'
    previous_report(out)
    rc, lines = run_main(capsys, bag, '--out', out)
    assert_damaged(rc, lines, bag)
    assert_previous_report(out)


# --- the picture -------------------------------------------------------------------------

def test_the_map_is_drawn_in_odom_along_the_path(tmp_path):
    """The robot drives 1 m forward along x: its path and the wall fits are in odom, so the
    right wall at y = -0.6 spans x from the first scan's to the last's."""
    bag = str(tmp_path / 'moving.bag')
    with rosbag.Bag(bag, 'w') as b:
        for k in range(20):
            t = rospy.Time.from_sec(10.0 + 0.2 * k)
            odom = Odometry()
            odom.header.stamp = t
            odom.pose.pose.position.x = 0.05 * k
            odom.pose.pose.orientation.w = 1.0
            scan = LaserScan()
            scan.header.stamp, scan.header.frame_id = t, neato.LASER_FRAME
            scan.angle_min, scan.angle_max = -math.pi, math.pi
            scan.angle_increment = math.pi / 180
            scan.range_min, scan.range_max = 0.02, 5.0
            scan.ranges = synthetic_ranges()
            b.write('/odom', odom, t)
            b.write('/scan', scan, t)
    analysis, _ = bag_report.analyse_bag(bag)
    assert [p.x for _, p in analysis.path] == pytest.approx([0.05 * k for k in range(20)])
    ys = [bag_report_plot.in_odom(pose, (start, end))[:, 1]
          for pose, side, start, end in analysis.wall_lines]
    assert all(side == 'right' for _, side, _, _ in analysis.wall_lines)
    assert all(y == pytest.approx(-WALL_RIGHT_M, abs=0.05) for line in ys for y in line)
    xs = [bag_report_plot.in_odom(pose, xy)[:, 0].mean() for _, pose, xy in analysis.points]
    assert xs[-1] - xs[0] == pytest.approx(0.05 * 15, abs=0.15)   # scans 1 and 16 drawn
    out = tmp_path / 'out'
    assert bag_report.main([bag, '--out', str(out)]) == 0
    assert (out / 'report.png').stat().st_size > 10000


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


def test_reference_option_scores_the_tracker_against_the_labels(bag_path, tmp_path, capsys):
    bag = bag_path('person_follow_2017-02-04')
    labels = os.path.join(os.path.dirname(bag), 'labels', 'person_follow_2017-02-04.person.csv')
    if not os.path.isfile(labels):
        pytest.skip('no labels beside the recordings')
    assert bag_report.main([bag, '--out', str(tmp_path), '--reference', labels]) == 0
    out = capsys.readouterr().out
    assert '199 scans scored' in out
    right = float(out.split('right ')[1].split(' %')[0])
    assert right >= 94.0                # the floor for this recording


def test_a_missing_reference_is_one_line_and_exit_2(bag_path, tmp_path, capsys):
    bag = bag_path('person_follow_2017-02-04')
    assert bag_report.main([bag, '--out', str(tmp_path), '--reference',
                            str(tmp_path / 'none.csv')]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'none.csv' in err[0]


def test_a_second_robots_odometry_on_the_same_topic_is_dropped_and_the_map_is_drawn():
    def odom(x, y, child='base_link'):
        msg = Odometry()
        msg.header.frame_id, msg.child_frame_id = 'odom', child
        msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
        msg.pose.pose.orientation.w = 1.0
        return msg
    a = bag_report.Analysis()
    scan = LaserScan(angle_min=0.0, angle_max=2.0 * math.pi, angle_increment=math.pi / 180.0,
                     range_min=0.02, range_max=5.0, ranges=[1.5] * 361)
    scan.header.frame_id = neato.LASER_FRAME
    for k in range(50):                      # ours drives along x; another robot sits at (7, 3)
        t = 0.1 * k
        a.on_odom(odom(0.02 * k, 0.0), t)
        a.on_odom(odom(7.0, 3.0), t + 0.05)
        a.on_scan(t + 0.06, scan)
    assert a.pose.x == pytest.approx(0.98) and a.pose.y == 0.0
    assert all(abs(p.y) < 1e-9 for _, p in a.path)
    assert a.map is not None and a.map.occupied().sum() > 100
