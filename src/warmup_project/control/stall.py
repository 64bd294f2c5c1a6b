"""A robot that is told to move and does not: pinned against something it cannot see. Pure.

The square runs on odometry, and only the laser pauses it. With the laser blind (a fault, a
dirty cover, a thing below its plane) the robot can drive into a wall and push against it for
good: the bumper is no reason to stop a square (the state machine starts one on a bump), and
a pinned robot's odometry stands still, so the side never ends. StallWatch says when the
commands have asked for motion for timeout_s while the odometry moved less than MOVED_M and
turned less than TURNED_RAD, or while a front switch stayed closed as the robot drove forward.

    watch = StallWatch(timeout_s=4.0)
    if watch.update(now_s, pose, linear_mps, angular_radps, front_pressed):
        ...   # give up: pinned
"""
import math

from warmup_project.geometry import angle_diff

ASKED_MPS = 0.03            # a command at least this fast forward or back asks for motion...
ASKED_RADPS = 0.2           # ...and so does one turning at least this fast
MOVED_M = 0.01              # ...which odometry shows as this much travel...
TURNED_RAD = 0.05           # ...or this much turn


class StallWatch(object):
    """update() -> True once the robot has been asked to move for timeout_s and has not (or
    has pushed forward against a closed front switch that long)."""

    def __init__(self, timeout_s):
        self.timeout_s = timeout_s
        self.reset()

    def reset(self):
        self._since = None          # (time, pose) where the asked-for motion began unanswered
        self._pressed_since = None  # when driving forward against a closed front switch began

    def update(self, now_s, pose, linear_mps, angular_radps, front_pressed=False):
        asked = abs(linear_mps) >= ASKED_MPS or abs(angular_radps) >= ASKED_RADPS
        if not asked or pose is None or not all(math.isfinite(v) for v in pose):
            self.reset()
            return False
        if self._since is None:
            self._since = (now_s, tuple(pose))
        else:
            t0, p0 = self._since
            if math.hypot(pose[0] - p0[0], pose[1] - p0[1]) >= MOVED_M or \
                    abs(angle_diff(pose[2], p0[2])) >= TURNED_RAD or now_s < t0:
                self._since = (now_s, tuple(pose))      # it moves: start again from here
        pushing = front_pressed and linear_mps > 0.0
        if not pushing:
            self._pressed_since = None
        elif self._pressed_since is None or now_s < self._pressed_since:
            self._pressed_since = now_s
        return now_s - self._since[0] >= self.timeout_s or (
            self._pressed_since is not None and now_s - self._pressed_since >= self.timeout_s)
