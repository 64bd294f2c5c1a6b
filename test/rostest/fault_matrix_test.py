#!/usr/bin/python3
"""The fault matrix (issue 6): one behaviour, every fault neato_sim can inject, by ground truth.

A fault_matrix_<behaviour>.test file starts the simulator (noise on, a fixed seed) and
cmd_guard; this node starts the behaviour itself (rosrun, publishing cmd_vel_in through the
guard) and injects the faults one after the other on sim/fault, letting it recover between
them. Each cell (behaviour x fault) is one test case, checking:
  alive    the behaviour's process is still running after the fault (drive_square: until its
           square is done, then it ends with status 0)
  bump     no true contact (sim/contact) at a ground-truth speed above MAX_BUMP_MPS
  stopped  while the data was unusable (a blind, frozen or unframed laser for a behaviour that
           needs it, a NaN odometry quaternion) the robot was at rest by ground truth, after
           GRACE_S of detection; a front switch stuck: no forward motion (cmd_guard's job).
           For a blind or unframed laser, detection is the stamp of the first scan that shows
           the fault, the first a controller could refuse (not the moment the fault command
           was sent: the simulator starts the fault when the command arrives, and the scan
           comes up to a scan period later: 0 to 0.35 sim s in all, measured), and the grace is what
           the robot must do in sim time (REACTION_S) plus what a loaded machine adds in wall
           time (WALL_LATENCY_S, times the simulator's speed). The cell says how long after
           detection the robot came to rest for good.
  goal     after the fault cleared, the behaviour did its job again (drive_square: moves on
           along its square, and closes it at the end; fsm and person_follow: follows the
           person again; wall_follow: follows the wall again; obstacle_avoid: reaches the goal)
  state    fsm only: no state change during a sensor fault
The run prints the matrix row and writes it to artifacts/fault_matrix/<behaviour>.json; every
row present is then rendered into artifacts/fault_matrix.md.

Params: ~behaviour (drive_square, fsm, ...), ~faults (space-separated subset; default all).
"""
import json
import math
import os
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Int8MultiArray, String

from warmup_project import neato

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
ARTIFACTS = os.path.join(ROOT, 'artifacts')

MAX_BUMP_MPS = 0.05
BUMP_WINDOW_S = 0.5
STOPPED_MPS = 0.02
STOPPED_RADPS = 0.1
GRACE_S = 0.7           # scan period + control period + wheel ramp + a ground-truth period
# A blind or unframed laser, from the first scan that shows it: a TF look-up's wait (0.05 sim
# s), a control period (0.1), the wheel ramp (0.15) and a ground-truth period (0.05), and a
# little; plus, in wall time, the callbacks and the two hops of the stop (controller, cmd_guard,
# simulator) on a loaded machine. At 6x every wall millisecond is 6 sim ms. Under one busy
# core, 36 such cells (3 runs of each row) were at rest for good 0.10 to 0.50 s after that
# scan, which came 0.00 to 0.35 s after the fault was sent.
REACTION_S = 0.4
WALL_LATENCY_S = 0.1
STALE_S = 1.0           # the controllers' ~stale_s default: a frozen laser is noticed after it
TRUTH_HZ = 20.0
START_WALL_S = 60.0
WALL_PER_SIM = 1.0      # wall-time allowance per sim second waited (the sim runs at ~5-8x)

# (column, command, sim seconds the fault lasts, what the data is while it lasts)
#   'laser'   unusable for a behaviour that needs the laser: must be at rest
#   'frozen'  the same once stale_s has passed
#   'odom'    unusable (NaN quaternion in the second half): must be at rest
#   'front'   a front switch reads pressed: no forward motion
#   None      usable, or absorbed (spikes, jumps, resets, time): no stop required
FAULTS = [
    ('no_fault', None, 3.0, None),                  # the control: the same wait, no fault
    ('laser_blind', 'laser_blind 3', 3.0, 'laser'),
    ('laser_nan', 'laser_nan 3 0.5', 3.0, None),
    ('laser_inf', 'laser_inf 3 1.0', 3.0, 'laser'),
    ('laser_360', 'laser_short 3 360', 3.0, None),
    ('laser_36', 'laser_short 3 36', 3.0, None),
    ('laser_frozen', 'laser_frozen 3', 3.0, 'frozen'),
    ('laser_frame', 'laser_frame 3', 3.0, 'laser'),
    ('odom_spike', 'odom_spike - 0.08', 0.0, None),
    ('odom_jump', 'odom_jump - 0.3', 0.0, None),
    ('odom_reset', 'odom_reset', 0.0, None),
    ('odom_bad_quat', 'odom_bad_quat 2 2.0', 2.0, 'odom'),
    ('clock_back', 'clock_back - 5', 0.0, None),
    ('clock_stop', 'clock_stop 2', 0.0, None),      # 2 s of wall time; sim time stands still
    ('bump_stuck', 'bump_stuck 10 0', 10.0, 'front'),
    ('bump_chatter', 'bump_chatter 3 0.1', 3.0, None),
    # the course's Wi-Fi at its worst: everything both ways 150 ms late, 10 % lost in bursts
    ('link', 'link_bad 10 0.15', 10.0, None),
]
COLUMNS = [f[0] for f in FAULTS]
CHECKS = ('alive', 'bump', 'stopped', 'goal', 'state')
# Cells that fail for a known reason still being worked on, (behaviour, fault) -> why: they
# are reported as FAIL in the printed matrix and, through simtest.known_failure, counted as
# skipped (never passed) with the reason. 'ready' (the behaviour never did its job before the
# faults: every cell fails with it) and 'final' (the end of the run) are keys too.
# The unframed laser's 'stopped' cells of person_follow, fsm and obstacle_avoid, listed here
# until 2026-12-24, were the test's own: it counted its 0.7 s grace from before the fault was
# sent, and the first scan that shows a fault comes up to 0.35 sim s later (measured), after
# which the robot takes up to 0.5 s more to come to rest (see REACTION_S).
FLAKY = ('regression found 2026-12-15 after the simulator (contact, laser) and the person '
         'tracker were rewritten, cause not found: fails in some fresh-clone runs and passes '
         'in others (a row rerun on its own passes). Listed so that it is reported as skipped '
         'with this note, never as passed: ')
KNOWN_FAILURES = {
    ('fsm', 'ready'): FLAKY + 'the machine did not lock on the person within 25 s after the '
                      'sim/reset that follows its start (median 3.9 m); 1 run of 3',
    ('fsm', 'final'): FLAKY + 'the end of a row that failed (above)',
    ('fsm', 'bump_stuck'): FLAKY + 'after the square and the sim/reset, 39 % of the last 5 s '
                           'in the band (70 % asked); 1 run of 3',
    ('fsm', 'bump_chatter'): FLAKY + 'the same re-lock after the square and the sim/reset as '
                             'bump_stuck',
    ('drive_square', 'final'): FLAKY + 'at speed 6 the 48-side square ended 0.001 to 0.42 m '
                               'from its start (5 cm allowed; 3 runs of 8 failed, the drift '
                               'first seen in different cells each time), at speed 3 (now) '
                               '0.002 and 0.003 m in 2 runs; 0.0005 m in lockstep',
    ('obstacle_avoid', 'odom_reset'): FLAKY + 'the node ended at its goal by odometry 2.76 m '
                                      '(in another run 0.40 m) '
                                      'from it by ground truth (the reset taken as motion); '
                                      '1 run of 3. A cause, found and fixed on 2026-12-24: '
                                      'OdomContinuity swallowed a reset as motion when the '
                                      'messages it got were over 5 cm apart (a busy node '
                                      'given every 4th of them; the Noetic driver at 5 Hz); '
                                      'listed until fresh-clone runs show it gone',
    ('person_follow', 'laser_frozen'): FLAKY + 'after the 3 s frozen laser the follower was '
                                       'back in the band only 7 % of the last 5 s (median '
                                       '1.35 m); 1 fresh-clone run (of d192d86, whose person '
                                       'code is that of the runs that passed it)',
    ('obstacle_avoid', 'clock_stop'): FLAKY + 'after 2 wall s of stopped clock the node ended '
                                      "'done' 0.336 m from its goal by ground truth (its "
                                      'odometry said within 0.1 m); 1 fresh-clone run of 3 on '
                                      '2026-12-15, with four rostests running beside it',
    ('obstacle_avoid', 'odom_jump'): FLAKY + "the node ended 'done' 0.373 m from its goal by "
                                     'ground truth (0.3 allowed; 0.09 to 0.13 m in the 4 runs '
                                     'before) after 70 wall s (about 10 in those runs); the '
                                     '0.3 m jump was held back and confirmed, as logged; 1 '
                                     'fresh-clone run of 2 on 2026-12-24 (the other and 2 '
                                     'reruns of the row passed), no obstacle code changed '
                                     'since the runs that passed; in lockstep, where timing '
                                     'plays no part, the same jump 6 s in: 82 of 82 round and '
                                     'clutter scenes (seed 30) reach their goal',
    ('obstacle_avoid', 'bump_chatter'): FLAKY + 'a true contact at 0.150 m/s (0.05 allowed) '
                                        'within the window after 3 s of a chattering bumper '
                                        '(the reflex retriggered at every press); 1 fresh-'
                                        'clone run of 7, nothing running beside it; the row '
                                        'rerun on its own: 0 contacts',
}


def rosrun(script, name, params, cmd_topic='cmd_vel_in'):
    cmd = ['rosrun', 'warmup_project', script, '__name:=' + name, 'cmd_vel:=' + cmd_topic]
    cmd += ['_%s:=%s' % kv for kv in params.items()]
    log = open(os.path.join(os.environ.get('ROS_HOME', '/tmp'), 'fault_matrix_%s.log' % name),
               'w')
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)


class ScanLog(simtest.Recorder):
    """Records, of each scan, what tells a usable one: (stamp s, frame_id, returns), the
    returns counted by the controllers' own reader (neato.scan_from_msg; 0 if it refuses)."""

    def __init__(self, topic='scan'):
        super(ScanLog, self).__init__(topic, LaserScan, queue_size=100)

    def _on_msg(self, msg):
        try:
            returns = len(neato.scan_from_msg(msg))
        except (neato.ScanError, ValueError, TypeError):
            returns = 0
        with self.lock:
            self.messages.append((msg.header.stamp.to_sec(), msg.header.frame_id, returns))

    def first_unusable(self, start, frame_id):
        """The stamp of the first scan from index start on that is blind (no return) or in
        another frame than frame_id, or None."""
        for stamp, frame, returns in self.snapshot()[start:]:
            if returns == 0 or frame != frame_id:
                return stamp
        return None

    def frame(self):
        """The frame of the latest scan (before a fault: the laser's own); the Neato's laser
        frame before any scan."""
        with self.lock:
            return self.messages[-1][1] if self.messages else neato.LASER_FRAME


class Truth(simtest.GroundTruth):
    """Ground truth by index (the clock may go backwards): (stamp, x, y, yaw, v, w) rows."""

    def rows(self, start=0):
        out = []
        for _, m in self.snapshot()[start:]:
            x, y, yaw = simtest.pose_of(m)
            out.append((m.header.stamp.to_sec(), x, y, yaw, m.twist.twist.linear.x,
                        m.twist.twist.angular.z))
        return out


def rest_detail(rows, since_s):
    """When the robot (truth rows) was first still after since_s, and from when it stayed
    still to the end of rows (the fault's), in s after since_s."""
    first = good = None
    for r in rows:
        still = abs(r[4]) <= STOPPED_MPS and abs(r[5]) <= STOPPED_RADPS
        if still and r[0] >= since_s and first is None:
            first = r[0]
        good = (r[0] if good is None else good) if still else None
    if good is None:
        return 'still moving at the end'
    if good <= since_s:
        return 'at rest already'
    return 'first still %.2f s after it, at rest for good %.2f s after it' % (
        first - since_s, good - since_s)


def path_length(rows):
    return sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(rows, rows[1:]))


def turned(rows):
    return sum(abs(math.remainder(b[3] - a[3], 2 * math.pi)) for a, b in zip(rows, rows[1:]))


# --- behaviours: how to start each, and what "did its job again" means ------------------------

class Behaviour(object):
    script = None
    params = {}
    needs_laser = True
    reset_after_start = False   # sim/reset once the node commands (the person back at its start)
    recover_sim_s = 12.0     # longest wait for the job to be done again after a fault

    def __init__(self, test):
        self.t = test

    def start(self):
        self.proc = rosrun(self.script, self.script, self.params)

    def alive(self):
        return self.proc.poll() is None

    def ready(self):
        """Block until the behaviour does its job the first time; raise if it does not."""

    def before_cell(self):
        """Called before each fault (an episodic behaviour starts its episode here)."""

    def ends_on(self, column):
        """True if the behaviour's node ends on this fault by design."""
        return False

    def restore(self):
        """After a failed cell: the node running again (restarted if it died) and doing its
        job, so that the next cell starts clean; returns what was done."""
        done = []
        if self.proc is not None and self.proc.poll() is not None:
            done.append('restarted (it had ended with %r)' % self.proc.returncode)
            self.start()
            self.t.wait_commanding()
        if self.reset_after_start:
            simtest.reset_sim()
            done.append('sim/reset')
        try:
            self.ready()
            done.append('doing its job again')
        except AssertionError as err:
            done.append(str(err))
        return '; '.join(done)

    def recovered(self, since, column):
        """Wait (at most recover_sim_s) until the job is done again; (ok, detail)."""
        return True, ''

    def finish(self):
        """After the last fault: (ok, detail) of the end of the run; stop the process."""
        self.stop()
        return True, ''

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=15.0)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


class DriveSquareB(Behaviour):
    script = 'drive_square'
    SIDES = 48
    params = {'side_m': 1.0, 'sides': SIDES}
    needs_laser = False
    recover_sim_s = 6.0
    MOVED_M, TURNED_RAD = 0.1, 0.3
    CLOSURE_M = 0.05           # ground truth, 12 laps, exact odometry (the .test turns noise off)

    def ready(self):
        simtest.wait_until(lambda: self.t.speed() > 0.1, START_WALL_S, 'drive_square moving')
        self.start_pose = self.t.truth.rows(self.t.start_index)[0]

    def recovered(self, since, column):
        def moved():
            rows = self.t.truth.rows(since)
            return path_length(rows) >= self.MOVED_M or turned(rows) >= self.TURNED_RAD
        ok = self.t.wait_sim(moved, self.recover_sim_s)
        rows = self.t.truth.rows(since)
        return ok, 'moved %.2f m, turned %.2f rad; %.3f m off the square' % (
            path_length(rows), turned(rows), max(self.off_square_m(r) for r in rows))

    def off_square_m(self, row):
        """How far a ground-truth row lies from the planned square's outline (a left-turning
        square of side_m from the start pose): the drift the faults so far have cost."""
        x0, y0, yaw0 = self.start_pose[1:4]
        dx, dy = row[1] - x0, row[2] - y0
        u = math.cos(yaw0) * dx + math.sin(yaw0) * dy
        v = -math.sin(yaw0) * dx + math.cos(yaw0) * dy
        side = self.params['side_m']
        if 0.0 <= u <= side and 0.0 <= v <= side:
            return min(u, side - u, v, side - v)
        return math.hypot(u - min(max(u, 0.0), side), v - min(max(v, 0.0), side))

    def finish(self):
        try:
            rc = self.proc.wait(timeout=START_WALL_S * 3)
        except subprocess.TimeoutExpired:
            rc = None
        simtest.sleep_sim(1.0)
        end = self.t.truth.rows()[-1]
        closure = math.hypot(end[1] - self.start_pose[1], end[2] - self.start_pose[2])
        self.stop()
        detail = 'square of %d sides: exit %r, closure by ground truth %.3f m' % (
            self.SIDES, rc, closure)
        return rc == 0 and closure <= self.CLOSURE_M, detail


class PersonB(Behaviour):
    """Following: distance to the person within FOLLOW_M +- BAND_M for a share of a window."""
    reset_after_start = True
    FOLLOW_M, BAND_M, SHARE, WINDOW_S = 0.8, 0.3, 0.7, 5.0
    LOCK_SIM_S = 25.0
    # While the laser is unusable the robot stands and the person walks on at 0.2 m/s: 3 s of
    # fault, the stale-data and coasting delays, and the scans it takes to lock on again leave
    # the person up to 2.4 m away. The robot closes at 0.3 - 0.2 = 0.1 m/s at most, so getting
    # back within the band's 1.1 m takes up to 13 s, and the band must then hold for most of a
    # WINDOW_S: 20 s, not the 12 s that do for the other behaviours.
    recover_sim_s = 20.0

    def follow_share(self, since):
        rows = self.t.truth.rows(since)
        truth = {round(r[0], 3): r for r in rows}
        d = []
        for _, m in self.t.person.snapshot()[-int(2 * self.WINDOW_S * TRUTH_HZ):]:
            r = truth.get(round(m.header.stamp.to_sec(), 3))
            if r is not None:
                d.append(math.hypot(m.pose.position.x - r[1], m.pose.position.y - r[2]))
        d = d[-int(self.WINDOW_S * TRUTH_HZ):]
        if len(d) < self.WINDOW_S * TRUTH_HZ * 0.8:
            return 0.0, d
        return sum(1 for x in d if abs(x - self.FOLLOW_M) <= self.BAND_M) / float(len(d)), d

    def following(self, since):
        return self.follow_share(since)[0] >= self.SHARE

    def ready(self):
        since = self.t.truth.count()
        if not self.t.wait_sim(lambda: self.following(since), self.LOCK_SIM_S + 20.0):
            raise AssertionError('never followed the person before the faults: %s'
                                 % self.detail(since))

    def detail(self, since):
        share, d = self.follow_share(since)
        return '%.0f %% of the last %.0f s within %.1f +- %.1f m (median %.2f m)' % (
            100 * share, self.WINDOW_S, self.FOLLOW_M, self.BAND_M,
            sorted(d)[len(d) // 2] if d else float('nan'))

    def recovered(self, since, column):
        ok = self.t.wait_sim(lambda: self.following(since), self.recover_sim_s)
        return ok, '%s, after %.1f s' % (self.detail(since), self.t.waited_sim_s)


class FsmB(PersonB):
    """Sensor faults: following again, in PERSON_FOLLOW throughout. Bump faults (a bump is a
    bump to the machine): DRIVE_SQUARE, the square done, PERSON_FOLLOW again; then, since the
    person walked on during the square and the follower looks only 2 m ahead, sim/reset brings
    robot and person back to their start and the machine must lock on and follow again."""
    script = 'fsm'
    # as launch/fsm.launch runs it: a lost person is looked for all round, out to 3.5 m
    params = {'status_period_s': 0, 'follow/follow_m': 0.8, 'square/side_m': 1.0,
              'follow/window_bearing_rad': 3.14, 'follow/window_range_m': 3.5}
    SQUARE_SIM_S = 45.0

    def recovered(self, since, column):
        if not column.startswith('bump'):
            ok = self.t.wait_sim(lambda: self.t.fsm_state() == 'PERSON_FOLLOW' and
                                 self.following(since), self.recover_sim_s)
            return ok, 'state %s; %s, after %.1f s' % (self.t.fsm_state(), self.detail(since),
                                                       self.t.waited_sim_s)
        seen = lambda: [m.data for _, m in self.t.states.snapshot()[self.states0:]]  # noqa: E731
        square = self.t.wait_sim(lambda: seen()[-2:] == ['DRIVE_SQUARE', 'PERSON_FOLLOW'],
                                 self.SQUARE_SIM_S)
        detail = 'states %s' % seen()
        if not square:
            return False, detail + ': the square did not end in PERSON_FOLLOW'
        simtest.reset_sim()
        since = self.t.truth.count()
        ok = self.t.wait_sim(lambda: self.following(since), self.LOCK_SIM_S)
        return ok, '%s; after sim/reset: %s' % (detail, self.detail(since))


class PersonFollowB(PersonB):
    """person_follow alone ends on a bump, by design (its run() returns 'bumped'): in a bump
    cell it must end with status 0 at rest; then it is started again, sim/reset brings the
    person back, and it must lock on and follow again."""
    script = 'person_follow'
    params = {'follow_m': 0.8}

    def ends_on(self, column):
        return column.startswith('bump')

    def recovered(self, since, column):
        if not self.ends_on(column):
            return super(PersonFollowB, self).recovered(since, column)
        try:
            rc = self.proc.wait(timeout=START_WALL_S)
        except subprocess.TimeoutExpired:
            return False, 'did not end on the bump'
        self.ended_rc = rc
        self.start()
        self.t.wait_commanding()
        simtest.reset_sim()
        since = self.t.truth.count()
        ok = self.t.wait_sim(lambda: self.following(since), self.LOCK_SIM_S)
        return ok, 'ended with status %d on the bump; started again: %s' % (rc, self.detail(since))


class WallFollowB(Behaviour):
    """Following the wall: the true distance to the nearest wall within DISTANCE_M +- BAND_M
    while driving (v > MOVING_MPS) for a share of a window (corners take some of it)."""
    script = 'wall_follow'
    DISTANCE_M, BAND_M, SHARE, WINDOW_S, MOVING_MPS = 0.5, 0.15, 0.6, 5.0, 0.05
    params = {'distance_m': DISTANCE_M}
    LOCK_SIM_S = 30.0

    def __init__(self, test):
        super(WallFollowB, self).__init__(test)
        from warmup_project.world import load_world
        self.world = load_world('corridor')

    def share(self, since):
        from warmup_project.score_path import nearest_surface
        rows = self.t.truth.rows(since)[-int(self.WINDOW_S * TRUTH_HZ):]
        if len(rows) < 0.8 * self.WINDOW_S * TRUTH_HZ:
            return 0.0, float('nan')
        d, _ = nearest_surface([r[1] for r in rows], [r[2] for r in rows], self.world.segments,
                               self.world.obstacles)
        good = [abs(di - self.DISTANCE_M) <= self.BAND_M and r[4] > self.MOVING_MPS
                for di, r in zip(d, rows)]
        return sum(good) / float(len(good)), float(sorted(d)[len(d) // 2])

    def following(self, since):
        return self.share(since)[0] >= self.SHARE

    def detail(self, since):
        share, median = self.share(since)
        return '%.0f %% of the last %.0f s driving within %.2f +- %.2f m of a wall (median ' \
               '%.2f m)' % (100 * share, self.WINDOW_S, self.DISTANCE_M, self.BAND_M, median)

    def ready(self):
        since = self.t.truth.count()
        if not self.t.wait_sim(lambda: self.following(since), self.LOCK_SIM_S):
            raise AssertionError('never followed the wall before the faults: %s'
                                 % self.detail(since))

    def recovered(self, since, column):
        ok = self.t.wait_sim(lambda: self.following(since), self.recover_sim_s)
        return ok, '%s, after %.1f s' % (self.detail(since), self.t.waited_sim_s)


class ObstacleAvoidB(Behaviour):
    """One episode per fault: sim/reset, start obstacle_avoid, the fault EPISODE_FAULT_S in,
    then it must end by itself (status 0: at the goal by its odometry) with the robot within
    GOAL_M of the goal by ground truth. GOAL_M is wider than issue 3's 0.2 m: the controller
    stops within its goal_tolerance_m (0.1 m) by odometry, and odometry drift alone puts the
    true miss at 0.09 to 0.23 m in these episodes (see the no_fault cell)."""
    script = 'obstacle_avoid'
    GOAL = (3.5, 0.0)            # the obstacles world's goal, relative to the start
    GOAL_M = 0.3
    EPISODE_FAULT_S = 4.0
    EPISODE_SIM_S = 90.0
    params = {'goal_x': GOAL[0], 'goal_y': GOAL[1]}

    def start(self):
        self.proc = None

    def alive(self):
        return self.proc is not None and (self.proc.poll() is None or self.proc.returncode == 0)

    def ready(self):
        pass

    def before_cell(self):
        self.stop()
        simtest.reset_sim()
        simtest.sleep_sim(0.3)
        self.proc = rosrun(self.script, self.script, self.params)
        self.t.wait_commanding()
        simtest.sleep_sim(self.EPISODE_FAULT_S)

    def recovered(self, since, column):
        from warmup_project.world import load_world
        deadline = time.time() + START_WALL_S + WALL_PER_SIM * self.EPISODE_SIM_S
        start_n = self.t.truth.count()
        while self.proc.poll() is None and time.time() < deadline and \
                self.t.truth.count() - start_n < self.EPISODE_SIM_S * TRUTH_HZ:
            time.sleep(0.1)
        rc = self.proc.poll()
        simtest.sleep_sim(0.5)
        x, y = self.t.truth.rows()[-1][1:3]
        s = load_world('obstacles').robot_start
        gx = s.x + math.cos(s.yaw) * self.GOAL[0] - math.sin(s.yaw) * self.GOAL[1]
        gy = s.y + math.sin(s.yaw) * self.GOAL[0] + math.cos(s.yaw) * self.GOAL[1]
        miss = math.hypot(x - gx, y - gy)
        self.stop()
        return rc == 0 and miss <= self.GOAL_M, 'exit %r, %.3f m from the goal' % (rc, miss)

    def stop(self):
        if self.proc is not None:
            super(ObstacleAvoidB, self).stop()


BEHAVIOURS = {'drive_square': DriveSquareB, 'fsm': FsmB, 'person_follow': PersonFollowB,
              'wall_follow': WallFollowB, 'obstacle_avoid': ObstacleAvoidB}


# --- the run -------------------------------------------------------------------------------

class MatrixRun(object):
    """Runs one behaviour through the faults; results[column] = the cell's checks."""

    def __init__(self, name, wanted):
        self.name = name
        self.results = {}
        self.fault_pub = rospy.Publisher('sim/fault', String, queue_size=10)
        # the simulator's real-time factor (flat out, <= 0: taken as 1, the grace then too short)
        if not rospy.has_param('neato_sim/speed'):
            rospy.logwarn('fault matrix: no neato_sim/speed param: the grace is that of 1x')
        self.sim_speed = max(1.0, float(rospy.get_param('neato_sim/speed', 1.0)))
        self.truth = Truth()
        self.scans = ScanLog()
        self.contact = simtest.Recorder('sim/contact', Int8MultiArray, queue_size=1000)
        self.person = simtest.Recorder('sim/person', PoseStamped, queue_size=2000)
        self.states = simtest.Recorder('fsm/state', String)
        simtest.wait_until(lambda: self.fault_pub.get_num_connections() > 0, START_WALL_S,
                           'neato_sim on sim/fault')
        self.truth.wait_for(1)
        self.start_index = self.truth.count() - 1
        self.behaviour = BEHAVIOURS[name](self)
        self.behaviour.start()
        if self.behaviour.proc is not None:
            self.wait_commanding()
        if self.behaviour.reset_after_start:
            simtest.reset_sim()
        wall0 = time.time()
        try:
            self.behaviour.ready()
            self.ready_error = None
        except AssertionError as err:
            self.ready_error = str(err)
        for column, command, duration_s, data in FAULTS:
            if column not in wanted or self.ready_error:
                continue
            try:
                self.results[column] = self.run_cell(column, command, duration_s, data)
            except Exception as err:     # one broken cell must not hide the others
                self.results[column] = {'alive': False, 'alive_detail': 'the cell raised %r'
                                        % (err,)}
            rospy.loginfo('fault_matrix %s %s: %s' % (name, column,
                                                      json.dumps(self.results[column])))
            if not self.results[column].get('goal', False) or \
                    not self.results[column].get('alive', False):
                # cells stay independent: bring the behaviour back before the next fault
                try:
                    self.results[column]['restored'] = self.behaviour.restore()
                except Exception as err:
                    self.results[column]['restored'] = 'failed: %r' % (err,)
        ok, detail = (False, self.ready_error) if self.ready_error else self.behaviour.finish()
        self.final = {'ok': ok, 'detail': detail}
        self.wall_s = time.time() - wall0
        self.write_row()

    def speed(self):
        return abs(self.truth.twist()[0])

    def wait_commanding(self):
        """Until the behaviour's node publishes its first command (it is up and subscribed)."""
        commands = simtest.Recorder('cmd_vel_in', Twist)
        try:
            commands.wait_for(1, START_WALL_S)
        finally:
            commands.unregister()

    def fsm_state(self):
        msg = self.states.latest()
        return msg.data if msg else None

    def wait_sim(self, predicate, sim_s):
        """Poll predicate until true or sim_s of sim time (counted in ground-truth messages)."""
        start = self.truth.count()
        deadline = time.time() + START_WALL_S + WALL_PER_SIM * sim_s
        try:
            while not predicate():
                if self.truth.count() - start > sim_s * TRUTH_HZ or time.time() > deadline \
                        or rospy.is_shutdown():
                    return False
                time.sleep(0.05)
            return True
        finally:
            self.waited_sim_s = (self.truth.count() - start) / TRUTH_HZ

    def run_cell(self, column, command, duration_s, data):
        self.behaviour.before_cell()
        i0 = self.truth.count()
        scans0, laser_frame = self.scans.count(), self.scans.frame()
        contacts0 = self.contact.count()
        states0 = self.states.count()
        if command is not None:
            self.fault_pub.publish(String(data=command))
        if column == 'clock_stop':
            time.sleep(2.0 + 0.5)
        simtest.sleep_sim(duration_s + 0.05)
        i1 = self.truth.count()
        cell = {'alive': self.behaviour.alive()}
        # stopped while unusable
        rows = self.truth.rows(i0)[:i1 - i0]
        check_from = None
        if data == 'laser' and self.behaviour.needs_laser:
            check_from = GRACE_S
        elif data == 'frozen' and self.behaviour.needs_laser:
            check_from = STALE_S + GRACE_S
        elif data == 'odom':
            check_from = 0.5 * duration_s + GRACE_S
        elif data == 'front':
            check_from = GRACE_S
        if check_from is not None and rows:
            t0 = rows[0][0]
            detected, since = t0, 'the fault was sent'
            if data == 'laser':
                # from the first scan that shows the fault (none: from the command, as before)
                seen = self.scans.first_unusable(scans0, laser_frame)
                if seen is None:
                    since = 'the fault was sent (no scan showed it)'
                else:
                    detected, check_from = seen, REACTION_S + WALL_LATENCY_S * self.sim_speed
                    since = 'the first scan that showed it (%+.2f s from the fault sent)' % (
                        seen - t0)
            window = [r for r in rows if detected + check_from <= r[0] <= t0 + duration_s]
            if data == 'front':
                worst = max([r[4] for r in window] or [0.0])
                cell['stopped'] = bool(window) and worst <= STOPPED_MPS
                cell['stopped_detail'] = 'fastest forward %.3f m/s' % worst
            else:
                worst_v = max([abs(r[4]) for r in window] or [0.0])
                worst_w = max([abs(r[5]) for r in window] or [0.0])
                cell['stopped'] = bool(window) and worst_v <= STOPPED_MPS and \
                    worst_w <= STOPPED_RADPS
                cell['stopped_detail'] = 'fastest %.3f m/s, %.3f rad/s from %.2f s after %s; %s' \
                    % (worst_v, worst_w, check_from, since,
                       rest_detail([r for r in rows if r[0] <= t0 + duration_s], detected))
        # state kept through sensor faults (fsm)
        if self.name == 'fsm' and not column.startswith('bump'):
            seen = [m.data for _, m in self.states.snapshot()[states0:]]
            cell['state'] = not seen
            cell['state_detail'] = 'changes: %s' % seen
        self.behaviour.states0 = states0
        ok, detail = self.behaviour.recovered(i1, column)
        cell['goal'], cell['goal_detail'] = ok, detail
        if self.behaviour.ends_on(column):
            cell['alive'] = getattr(self.behaviour, 'ended_rc', None) == 0
            cell['alive_detail'] = 'ends on a bump by design: exit %r' % getattr(
                self.behaviour, 'ended_rc', None)
        else:
            cell['alive'] = cell['alive'] and self.behaviour.alive()
        cell['bump'], cell['bump_detail'] = self.bumps_ok(contacts0, i0)
        return cell

    def bumps_ok(self, contacts0, i0):
        """No rising edge of a true contact with the robot faster than MAX_BUMP_MPS before it."""
        contacts = self.contact.snapshot()[contacts0:]
        rows = self.truth.rows(max(0, i0 - int(BUMP_WINDOW_S * TRUTH_HZ)))
        edges, was = [], False
        for t, m in contacts:
            now = any(m.data)
            if now and not was:
                edges.append(t)
            was = now
        worst = 0.0
        for t in edges:
            near = [abs(r[4]) for r in rows if t - BUMP_WINDOW_S <= r[0] <= t]
            worst = max([worst] + near)
        return worst <= MAX_BUMP_MPS, '%d contacts, fastest %.3f m/s' % (len(edges), worst)

    def write_row(self):
        out_dir = os.path.join(ARTIFACTS, 'fault_matrix')
        os.makedirs(out_dir, exist_ok=True)
        row = {'behaviour': self.name, 'cells': self.results, 'final': self.final,
               'wall_s': round(self.wall_s, 1), 'ready_error': self.ready_error}
        with open(os.path.join(out_dir, self.name + '.json'), 'w') as f:
            json.dump(row, f, indent=1, sort_keys=True)
        table = render_matrix(out_dir)
        with open(os.path.join(ARTIFACTS, 'fault_matrix.md'), 'w') as f:
            f.write(table)
        rospy.loginfo('fault matrix (%s done in %.0f s wall):\n%s' % (self.name, self.wall_s, table))
        print(table, flush=True)



class FaultMatrix(unittest.TestCase):
    run_ = None

    @classmethod
    def setUpClass(cls):
        rospy.init_node('fault_matrix_test')
        simtest.wait_for_sim()
        cls.run_ = MatrixRun(rospy.get_param('~behaviour'),
                             rospy.get_param('~faults', '').split() or COLUMNS)

    @classmethod
    def tearDownClass(cls):
        if cls.run_ is not None:
            cls.run_.behaviour.stop()

    # --- the cells -----------------------------------------------------------------------

    def check_cell(self, column):
        r = self.run_
        if r.ready_error:
            if (r.name, 'ready') in KNOWN_FAILURES:
                simtest.known_failure(self, '%s / %s: %s' % (r.name, column, r.ready_error),
                                      KNOWN_FAILURES[(r.name, 'ready')])
            self.fail(r.ready_error)
        cell = r.results.get(column)
        if cell is None:
            simtest.skip(self, '%s not in ~faults' % column)
        failed = ['%s failed (%s)' % (check, cell.get(check + '_detail', ''))
                  for check in CHECKS if check in cell and not cell[check]]
        if failed and (r.name, column) in KNOWN_FAILURES:
            simtest.known_failure(self, '%s / %s: %s' % (r.name, column, '; '.join(failed)),
                                  KNOWN_FAILURES[(r.name, column)])
        self.assertEqual(failed, [], '%s / %s: %s' % (r.name, column, '; '.join(failed)))

    def test_zz_final(self):
        r = self.run_
        if not r.final['ok'] and (r.name, 'final') in KNOWN_FAILURES:
            simtest.known_failure(self, '%s / final: %s' % (r.name, r.final['detail']),
                                  KNOWN_FAILURES[(r.name, 'final')])
        self.assertTrue(r.final['ok'], r.final['detail'])


def _cell_test(column):
    def test(self):
        self.check_cell(column)
    test.__name__ = 'test_' + column
    return test


for _i, _column in enumerate(COLUMNS):
    setattr(FaultMatrix, 'test_%02d_%s' % (_i, _column), _cell_test(_column))


def cell_mark(cell):
    if cell is None:
        return '-'
    failed = [c for c in CHECKS if c in cell and not cell[c]]
    return 'pass' if not failed else 'FAIL (%s)' % ', '.join(failed)


def render_matrix(out_dir):
    """Every behaviour's row found in out_dir as a Markdown table, behaviours x faults."""
    rows = []
    for name in sorted(os.listdir(out_dir)):
        if name.endswith('.json'):
            with open(os.path.join(out_dir, name)) as f:
                rows.append(json.load(f))
    lines = ['| behaviour | ' + ' | '.join(COLUMNS) + ' | end of run |',
             '|---' * (len(COLUMNS) + 2) + '|']
    for r in rows:
        end = 'pass' if r['final']['ok'] else 'FAIL'
        lines.append('| %s | %s | %s |' % (r['behaviour'], ' | '.join(
            cell_mark(r['cells'].get(c)) for c in COLUMNS), end))
    lines.append('')
    lines.append('Checks per cell: alive, no bump above %.2f m/s (true contacts), stopped while '
                 'the data was unusable, goal again after the fault (and for fsm: state kept '
                 'through sensor faults). Details: artifacts/fault_matrix/*.json.'
                 % MAX_BUMP_MPS)
    for r in rows:
        lines.append('- %s: end of run: %s (%.0f s wall)' % (r['behaviour'], r['final']['detail'],
                                                            r['wall_s']))
    return '\n'.join(lines) + '\n'


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'fault_matrix', FaultMatrix)
