"""Odometry the controllers can trust: spikes dropped, resets absorbed; poses by stamp. Pure.

The real Neato's odometry pose is good but not clean: the recordings hold jumps of more
than 5 cm between two 20 Hz messages, and `reset_odom` (or a driver restart) moves the
pose back to (0, 0) in the middle of a run. A square planned in odom, or a goal fixed in
odom, would be thrown off by either.

OdomContinuity takes raw poses and gives a continuous pose:
  - a pose that implies a speed above max_speed_mps (or a turn rate above max_turn_radps)
    since the last accepted one is a *jump*: it is held back;
  - a jump that is not confirmed by the next messages (the pose comes back) was a spike,
    and is dropped;
  - a jump confirmed by `confirm` consecutive messages that agree with each other (each,
    position and heading, where the one before puts it, moved on by the robot's velocity:
    the last one before the jump, then the jumped messages' own; at most AGREE_GAP_S apart)
    is a *reset*: it is accepted, and an offset is kept so that the pose handed out carries
    on from where it was, moved on by the robot's last velocity over the gap (the motion
    between the last good message and the first jumped one is not measured, only
    predicted). The controllers never see the discontinuity.
Agreement with a pending jump is judged before plausibility against the last good pose:
otherwise a jump still being judged turns plausible once enough time has passed since that
pose. With odometry at 5 Hz, as the Noetic driver sends it, or every fourth 20 Hz message
reaching a busy node, a driving robot's messages are 6 cm apart, and a reset used to be
swallowed as motion that way. A message repeating the last pending one's stamp is no
second look, and is not counted.

    odom = OdomContinuity()
    pose = odom.update(t_s, raw_pose)   # Pose2D, or None while a jump is being judged
"""
import math

from warmup_project.geometry import Pose2D, angle_diff, compose, inverse, wrap_angle

MAX_SPEED_MPS = 1.0        # the robot does 0.3 m/s; anything past this is not motion
MAX_TURN_RADPS = 6.0       # the robot turns at 2.4 rad/s at most
SLACK_M = 0.02             # position change always allowed between two messages
SLACK_RAD = 0.05           # heading change always allowed
CONFIRM = 3                # messages that must agree before a jump counts as a reset
AGREE_SHARE = 0.7          # ...agreeing within this share of a jump's own bounds (SLACK +
                           # max speed * dt) of where the one before, moved on by the velocity,
                           # puts it: at 20 Hz 4.9 cm (a velocity the prediction missed has room:
                           # a turn that began in the gap), never as much as a jump, so that a
                           # spike never agrees with the messages after it
AGREE_GAP_S = 0.5          # ...and at most this far apart (a long silence says nothing)
MIN_RATE_DT_S = 0.02       # a velocity is measured over at least this long


class OdomContinuity(object):
    def __init__(self, max_speed_mps=MAX_SPEED_MPS, max_turn_radps=MAX_TURN_RADPS,
                 confirm=CONFIRM):
        self.max_speed_mps, self.max_turn_radps, self.confirm = (
            max_speed_mps, max_turn_radps, confirm)
        self.reset()

    def reset(self):
        self.offset = Pose2D(0.0, 0.0, 0.0)   # continuous = offset o raw
        self.last_raw = None
        self.last_t = None
        self.pending = []                     # (t, raw pose) of an unconfirmed jump
        self.rate = Pose2D(0.0, 0.0, 0.0)     # last motion per second, in the robot's frame
        self.spikes = 0
        self.resets = 0

    def _plausible(self, a, b, dt_s):
        dt_s = max(dt_s, 0.0)
        step = math.hypot(b[0] - a[0], b[1] - a[1])
        turn = abs(angle_diff(b[2], a[2]))
        return (step <= SLACK_M + self.max_speed_mps * dt_s and
                turn <= SLACK_RAD + self.max_turn_radps * dt_s)

    def update(self, t_s, raw):
        """Take a raw odometry pose; the continuous pose, or None while judging a jump."""
        raw = Pose2D(*raw)
        if self.last_raw is None or (self.last_t is not None and t_s < self.last_t):
            # the first pose, or time went backwards (a replay restarted): start afresh
            self.last_raw, self.last_t, self.pending = raw, t_s, []
            self.rate = Pose2D(0.0, 0.0, 0.0)
            return compose(self.offset, raw)
        if self.pending and t_s <= self.pending[-1][0]:
            return None               # the last pending message again: no second look
        if self.pending and self._agrees(t_s, raw):
            self.pending.append((t_s, raw))     # one more message where the jump put it
        elif self._plausible(self.last_raw, raw, t_s - self.last_t):
            if self.pending:
                self.spikes += 1      # the pose came back: what jumped was a spike
            self.pending = []
            self._remember(t_s, raw)
            return compose(self.offset, raw)
        else:
            # a jump (or, while judging one, a message that fits neither it nor the pose
            # before it: jumping about): hold it, and judge again from this one
            self.pending = [(t_s, raw)]
        if len(self.pending) < self.confirm:
            return None
        # confirmed: the odometry frame moved. The continuous pose carries on from where it
        # was, moved by the last velocity over the unmeasured gap to the first jumped pose
        # (at 5 Hz a turn that starts in the gap leaves the heading off by a few degrees)
        first_t, first = self.pending[0]
        gap_s = max(first_t - self.last_t, 0.0)
        predicted = compose(compose(self.offset, self.last_raw),
                            Pose2D(self.rate.x * gap_s, self.rate.y * gap_s,
                                   self.rate.yaw * gap_s))
        self.offset = compose(predicted, inverse(first))
        self.resets += 1
        self.pending = []
        self.last_raw, self.last_t = raw, t_s
        return compose(self.offset, raw)

    def _agrees(self, t_s, raw):
        """Whether raw (at t_s) is where the last pending message puts it, moved on by the
        velocity of the pending messages (with one, the last before the jump)."""
        t_last, last = self.pending[-1]
        dt_s = t_s - t_last
        if not 0.0 < dt_s <= AGREE_GAP_S:
            return False
        rate = self.rate
        if len(self.pending) > 1:
            rate = self._rate_between(self.pending[-2][0], self.pending[-2][1], t_last, last) \
                or rate
        there = compose(last, Pose2D(rate.x * dt_s, rate.y * dt_s, rate.yaw * dt_s))
        return (math.hypot(raw[0] - there.x, raw[1] - there.y) <=
                AGREE_SHARE * (SLACK_M + self.max_speed_mps * dt_s) and
                abs(angle_diff(raw[2], there.yaw)) <=
                AGREE_SHARE * (SLACK_RAD + self.max_turn_radps * dt_s))

    def _remember(self, t_s, raw):
        """Accept raw as the latest good pose, and the motion per second that led to it."""
        self.rate = self._rate_between(self.last_t, self.last_raw, t_s, raw) or self.rate
        self.last_raw, self.last_t = raw, t_s

    @staticmethod
    def _rate_between(t0_s, pose0, t1_s, pose1):
        """The motion per second from pose0 to pose1, in pose0's frame; None if they are less
        than MIN_RATE_DT_S apart."""
        dt_s = t1_s - t0_s
        if not dt_s >= MIN_RATE_DT_S:
            return None
        step = compose(inverse(pose0), pose1)
        return Pose2D(step.x / dt_s, step.y / dt_s, step.yaw / dt_s)


HISTORY_S = 2.0            # PoseHistory keeps this much of the past


class PoseHistory(object):
    """The robot's recent poses by their stamps: where was it when a scan was taken?

    A controller's callbacks run on one thread per topic, so when the machine is busy a scan
    can be handled before the odometry message of the same instant, or well after it. Pairing
    the scan with the pose at its own stamp (interpolated between the two odometry messages
    around it) keeps its points where they were seen, however late the callbacks run.

        history = PoseHistory()
        history.add(odom_stamp_s, pose)      # every accepted odometry pose
        seen_from = history.at(scan_stamp_s) # Pose2D, or None with no history
    """

    def __init__(self, keep_s=HISTORY_S):
        self.keep_s = keep_s
        self.reset()

    def reset(self):
        self.poses = []            # (stamp_s, Pose2D), oldest first

    def add(self, stamp_s, pose):
        # a new list each time, never changed in place: at() runs on another thread (the
        # scan callback's) and reads the list it took once
        poses = self.poses
        if poses and stamp_s < poses[-1][0]:
            poses = []             # time went backwards (a sim reset): the past is gone
        first = 0
        while len(poses) - first > 1 and stamp_s - poses[first][0] > self.keep_s:
            first += 1
        self.poses = poses[first:] + [(stamp_s, pose)]

    def at(self, stamp_s):
        """The pose at stamp_s, interpolated between the poses around it; the newest pose for
        a stamp after the newest, an unknown stamp (0), or one older than the whole history
        (the clock went back: the stamp belongs to another timeline)."""
        poses = self.poses         # once: add() may replace it meanwhile
        if not poses:
            return None
        if not stamp_s or stamp_s >= poses[-1][0] or stamp_s < poses[0][0]:
            return poses[-1][1]
        lo, hi = 0, len(poses) - 1
        while hi - lo > 1:                    # the last pose at or before stamp_s
            mid = (lo + hi) // 2
            if poses[mid][0] <= stamp_s:
                lo = mid
            else:
                hi = mid
        (t0, a), (t1, b) = poses[lo], poses[hi]
        u = (stamp_s - t0) / (t1 - t0) if t1 > t0 else 1.0
        return Pose2D(a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
                      wrap_angle(a.yaw + u * angle_diff(b.yaw, a.yaw)))


ODOM_CHILD_FRAMES = ('base_link', 'base_footprint')  # the Neato's (and the 2020 Gazebo's)
ODOM_PARENT_FRAMES = ('odom',)     # the odometry frame of both drivers
SOURCE_CONFIRM_S = 0.5             # a jumped pose is a new timeline (a reset) only when poses
                                   # agreeing with it, and none continuing the old one, keep
                                   # coming for this long: another robot's /odom interleaved
                                   # with ours (at 7 to 20 Hz) always sends one sooner


class OdomSourceFilter(object):
    """Which /odom messages are this robot's: a second robot's on the same topic is dropped.

    A message is accepted when its frames are the odometry's (frame_id in parent_frames,
    child_frame_id in child_frames; empty ids are taken as the defaults), and its pose
    continues the accepted ones (moved at most max_speed_mps, turned at most max_turn_radps
    since the last, plus the slack). A pose that does not is held as a candidate jump: a
    reset of our odometry is accepted once poses continuing it (the same speed limits) have
    come for SOURCE_CONFIRM_S with no pose continuing the old timeline in
    between; a pose that continues the old timeline drops the candidates (they were another
    robot's, or spikes). Pure; poses are Pose2D or (x, y, yaw).

        source = OdomSourceFilter()
        if source.accept(t_s, pose, msg.child_frame_id, msg.header.frame_id):
            use(pose)
    """

    def __init__(self, child_frames=ODOM_CHILD_FRAMES, parent_frames=ODOM_PARENT_FRAMES,
                 max_speed_mps=MAX_SPEED_MPS, max_turn_radps=MAX_TURN_RADPS,
                 confirm_s=SOURCE_CONFIRM_S):
        self.child_frames = tuple(f.lstrip('/') for f in child_frames)
        self.parent_frames = tuple(f.lstrip('/') for f in parent_frames)
        self.max_speed_mps, self.max_turn_radps = max_speed_mps, max_turn_radps
        self.confirm_s = confirm_s
        self.reset()

    def reset(self):
        self.last = None            # (t, pose) of the last accepted message
        self.pending = []           # (t, pose) of consecutive jumped poses agreeing
        self.rejected = 0           # messages dropped, for a diagnostic

    def _frames_ok(self, child_frame_id, frame_id):
        child = (child_frame_id or '').lstrip('/') or self.child_frames[0]
        parent = (frame_id or '').lstrip('/') or self.parent_frames[0]
        return child in self.child_frames and parent in self.parent_frames

    def _continues(self, a, b, dt_s):
        dt_s = max(dt_s, 0.0)
        return (math.hypot(b[0] - a[0], b[1] - a[1]) <= SLACK_M + self.max_speed_mps * dt_s
                and abs(angle_diff(b[2], a[2])) <= SLACK_RAD + self.max_turn_radps * dt_s)

    def accept(self, t_s, pose, child_frame_id='', frame_id=''):
        """True when this message is this robot's odometry (and it becomes the last one)."""
        if not self._frames_ok(child_frame_id, frame_id) or not all(
                math.isfinite(v) for v in pose[:3]):
            self.rejected += 1
            return False
        pose = tuple(float(v) for v in pose[:3])
        if self.last is None or t_s < self.last[0]:
            self.last, self.pending = (t_s, pose), []      # the first, or a replay restarted
            return True
        if self._continues(self.last[1], pose, t_s - self.last[0]):
            self.pending = []
            self.last = (t_s, pose)
            return True
        if self.pending and not self._continues(self.pending[-1][1], pose,
                                                t_s - self.pending[-1][0]):
            self.pending = []       # jumping about: judge again from this one
        self.pending.append((t_s, pose))
        if self.pending[-1][0] - self.pending[0][0] >= self.confirm_s:
            self.pending = []       # the old timeline stopped, this one went on: a reset
            self.last = (t_s, pose)
            return True
        self.rejected += 1
        return False
