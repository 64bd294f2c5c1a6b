"""The wall being followed, kept in odom: a tracker of wall fits (for control/wall_law.py).

A fit that agrees with the tracked wall (within a gate on angle and offset, wider for a
young track) is blended in; a glimpse of another wall is not. The wall is read back from
any pose as the (distance_m, angle_rad) pair the wall law wants; it stays in odom, so
blending adds no lag, only odometry's slow drift. Pure: no rospy.
"""
import math

from warmup_project.geometry import to_parent, wrap_half_turn

DEFAULT_GATE_ANGLE_RAD = math.radians(8.0)   # a fit within this angle...
DEFAULT_GATE_OFFSET_M = 0.08                 # ...and this offset of the tracked wall: same wall
DEFAULT_BLEND = 0.5               # weight of a new fit in the tracked wall (still in odom)
YOUNG_UPDATES = 5                 # a track's first fits are gated YOUNG_GATE_FACTOR times wider:
YOUNG_GATE_FACTOR = 2.5           # the fit it started from, at a corner, may be rough


class TrackedWall(object):
    """The wall being followed, kept in odom: a line through `point` along unit `direction`
    (oriented the way the robot drives along it), and the farthest forward end seen on it.

    Fits that agree with it (gates) are blended in; it is read back from any pose as the
    (distance_m, angle_rad) pair the law wants. The wall is still in odom, so blending
    adds no lag, only odometry's slow drift.
    """

    def __init__(self, pose, wall, gate_angle_rad=DEFAULT_GATE_ANGLE_RAD,
                 gate_offset_m=DEFAULT_GATE_OFFSET_M, blend=DEFAULT_BLEND):
        self.gate_angle_rad = gate_angle_rad
        self.gate_offset_m = gate_offset_m
        self.blend = blend
        self.point, self.direction, end = self._odom_line(pose, wall)
        self.end_along_m = self._along(end)
        self.end_was_ahead = self.passed_end_m(pose) < 0.0
        self.updates = 0

    @staticmethod
    def _odom_line(pose, wall):
        start, end = to_parent(pose, wall.start_xy), to_parent(pose, wall.end_xy)
        heading = pose.yaw + wall.angle_rad
        return start, (math.cos(heading), math.sin(heading)), end

    def _along(self, p):
        dx, dy = p[0] - self.point[0], p[1] - self.point[1]
        return dx * self.direction[0] + dy * self.direction[1]

    def _offset(self, p):
        dx, dy = p[0] - self.point[0], p[1] - self.point[1]
        return dx * self.direction[1] - dy * self.direction[0]

    @property
    def end_xy(self):
        return (self.point[0] + self.direction[0] * self.end_along_m,
                self.point[1] + self.direction[1] * self.end_along_m)

    def agrees(self, pose, wall):
        """Whether a fit (base_link, seen from pose) is this wall."""
        start, u, end = self._odom_line(pose, wall)
        angle = math.atan2(self.direction[0] * u[1] - self.direction[1] * u[0],
                           self.direction[0] * u[0] + self.direction[1] * u[1])
        mid = (0.5 * (start[0] + end[0]), 0.5 * (start[1] + end[1]))
        widen = YOUNG_GATE_FACTOR if self.updates < YOUNG_UPDATES else 1.0
        return (abs(angle) <= widen * self.gate_angle_rad and
                abs(self._offset(mid)) <= widen * self.gate_offset_m)

    def update(self, pose, wall):
        """Blend in a fit that agrees (call agrees() first); the end moves only forward."""
        start, u, end = self._odom_line(pose, wall)
        old_end = self.end_xy
        # blend the feet of the perpendicular from the robot, and the directions
        foot_old = self.foot(pose)
        foot_new = to_parent(pose, wall.foot_xy)
        angle = math.atan2(self.direction[0] * u[1] - self.direction[1] * u[0],
                           self.direction[0] * u[0] + self.direction[1] * u[1])
        heading = math.atan2(self.direction[1], self.direction[0]) + self.blend * angle
        self.direction = (math.cos(heading), math.sin(heading))
        self.point = (foot_old[0] + self.blend * (foot_new[0] - foot_old[0]),
                      foot_old[1] + self.blend * (foot_new[1] - foot_old[1]))
        self.end_along_m = max(self._along(old_end), self._along(end))
        self.updates += 1
        if self.passed_end_m(pose) < 0.0:
            self.end_was_ahead = True

    def foot(self, pose):
        t = self._along((pose.x, pose.y))
        return (self.point[0] + self.direction[0] * t, self.point[1] + self.direction[1] * t)

    def seen_from(self, pose):
        """(distance_m, angle_rad) of the tracked line from pose, as a WallEstimate gives them."""
        distance = abs(self._offset((pose.x, pose.y)))
        heading = math.atan2(self.direction[1], self.direction[0])
        angle = wrap_half_turn(heading - pose.yaw)
        return distance, angle

    def passed_end_m(self, pose):
        """How far the robot's centre is past the farthest end seen, along the wall."""
        return self._along((pose.x, pose.y)) - self.end_along_m
