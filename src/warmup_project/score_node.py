"""The scorer's ROS face: ground truth in, figures out (the logic is in score.py).

Subscribes (relative names):
  sim/ground_truth  nav_msgs/Odometry in `world`, the true twist in base_link
  sim/person        geometry_msgs/PoseStamped in `world` (worlds with a person)
  bump              std_msgs/Int8MultiArray (a 2017 driver's neato_node/Bump: bump_relay)
  cmd_vel           geometry_msgs/Twist (counted; for latency figures later)
  sim/contact       std_msgs/Int8MultiArray, the body touching something (ground truth)
Offers:
  score/report      std_srvs/Trigger: success true, message = the figures so far as JSON
  score/figures     std_msgs/String, latched, the JSON figures, republished every ~period_s
At shutdown the figures go to the log and, if ~result is set, to that JSON file.

Params (read once; see score.py for what each figure means):
  ~task ('any')            square, wall, person, goal or any (every figure it can compute)
  ~world ('')              world name or YAML path, for the distance to walls (wall task)
  ~result ('')             JSON file to write the figures to at shutdown ('' = none)
  ~side_m (1.0)            square side
  ~follow_m (0.8), ~band_m (0.2)                   person
  ~distance_m (0.5), ~wall_band_m (0.05)           wall
  ~goal_x, ~goal_y (unset = no goal figures)       goal, in the robot's start frame
  ~goal_tolerance_m (0.2)
  ~turn_rate_radps (0.3), ~moving_mps (0.02), ~min_side_m (0.15), ~min_corner_deg (30),
  ~settle_s (2.0), ~bump_window_s (0.5)            segmentation (see score.py)
  ~period_s (1.0)          how often score/figures is republished
"""
import json
import math
import os
import threading

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Int8MultiArray, String
from std_srvs.srv import Trigger, TriggerResponse

from warmup_project import neato, ros_node, score
from warmup_project.params import Param, ParamError, read_params

UNSET = ''     # a goal coordinate left unset
PARAMS = (
    Param('task', 'any', 'which figures to compute', choices=score.TASKS),
    Param('world', '', 'world name or YAML path, for distances to walls (\'\' = none)'),
    Param('result', '', 'JSON file to write the figures to at shutdown (\'\' = none)'),
    Param('side_m', 1.0, 'square side, m', low=0.0, low_open=True),
    Param('follow_m', 0.8, 'person follow distance, m', low=0.0, low_open=True),
    Param('band_m', 0.2, 'person band half-width, m', low=0.0, low_open=True),
    Param('distance_m', 0.5, 'wall distance, m', low=0.0, low_open=True),
    Param('wall_band_m', 0.05, 'wall band half-width, m', low=0.0, low_open=True),
    Param('goal_x', UNSET, 'goal x in the start frame, m (\'\' = no goal)'),
    Param('goal_y', UNSET, 'goal y in the start frame, m (\'\' = no goal)'),
    Param('goal_tolerance_m', 0.2, 'goal reached within this, m', low=0.0, low_open=True),
    Param('turn_rate_radps', score.TURN_RATE_RADPS, 'yaw rate that counts as turning, rad/s',
          low=0.0, low_open=True),
    Param('moving_mps', score.MOVING_MPS, 'speed that counts as driving, m/s',
          low=0.0, low_open=True),
    Param('min_side_m', score.MIN_SIDE_M, 'shortest straight that counts as a side, m',
          low=0.0),
    Param('min_corner_deg', score.MIN_CORNER_DEG, 'smallest heading change that is a corner, deg',
          low=0.0, high=180.0),
    Param('settle_s', score.SETTLE_S, 'wall: judge a straight this long after it starts, s',
          low=0.0),
    Param('bump_window_s', score.BUMP_WINDOW_S, 'impact speed window before a press, s',
          low=0.0),
    Param('period_s', 1.0, 'score/figures republish period, s', low=0.05, high=60.0),
)


def _goal_coordinate(value, name):
    """A goal param: '' (unset) gives None, anything else must be a finite number."""
    if value in (UNSET, None):
        return None
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ParamError('~%s = %r: must be a number (m) or unset' % (name, value))
    if not math.isfinite(number):
        raise ParamError('~%s = %r: must be finite' % (name, value))
    return number


def config_from_params(p):
    """A score.ScoreConfig from the node's params (loads the world if one is named)."""
    segments = obstacles = start_pose = None
    if p.world:
        from warmup_project.world import load_world    # only the loader, no simulation
        world = load_world(p.world)
        segments, obstacles = world.segments, world.obstacles
        start_pose = tuple(world.robot_start)
    return score.ScoreConfig(
        task=p.task, side_m=p.side_m, follow_m=p.follow_m, band_m=p.band_m,
        distance_m=p.distance_m, wall_band_m=p.wall_band_m,
        goal_x=_goal_coordinate(p.goal_x, 'goal_x'), goal_y=_goal_coordinate(p.goal_y, 'goal_y'),
        goal_tolerance_m=p.goal_tolerance_m, segments=segments, obstacles=obstacles,
        start_pose=start_pose,
        turn_rate_radps=p.turn_rate_radps, moving_mps=p.moving_mps, min_side_m=p.min_side_m,
        min_corner_deg=p.min_corner_deg, settle_s=p.settle_s, bump_window_s=p.bump_window_s)


def _stamp_s(header):
    """A message's stamp in s, or now when it carries none."""
    s = header.stamp.to_sec()
    return s if s > 0.0 else rospy.get_time()


class ScoreNode(object):
    def __init__(self):
        self.params = read_params(PARAMS, rospy.get_param, prefix='~')
        self.scorer = score.Scorer(config_from_params(self.params))
        self.lock = threading.Lock()
        self.last_t = None
        self.pub = rospy.Publisher('score/figures', String, queue_size=1, latch=True)
        self.subs = [
            rospy.Subscriber('sim/ground_truth', Odometry, self.on_truth, queue_size=50),
            rospy.Subscriber('sim/person', PoseStamped, self.on_person, queue_size=50),
            rospy.Subscriber('bump', Int8MultiArray, self.on_bump, queue_size=50),
            rospy.Subscriber('cmd_vel', Twist, self.on_cmd, queue_size=50),
            rospy.Subscriber('sim/contact', Int8MultiArray, self.on_contact, queue_size=50),
        ]
        self.srv = rospy.Service('score/report', Trigger, self.on_report)
        self._written = False
        rospy.on_shutdown(self.finish)

    def on_truth(self, msg):
        sample = score.pose_sample(msg)
        t = sample[0] if sample[0] > 0.0 else rospy.get_time()
        with self.lock:
            if self.last_t is not None and t < self.last_t - 1e-6:
                rospy.logwarn('score: time went back (%.2f -> %.2f s): a new run, figures '
                              'cleared' % (self.last_t, t))
                self.scorer.clear()
            elif self.scorer.jumped(t, sample[1], sample[2]):
                rospy.logwarn('score: the robot jumped at %.2f s, further than it can drive '
                              '(sim/reset): a new run, figures cleared' % t)
                self.scorer.clear()
            self.last_t = t
            self.scorer.add_pose(t, *sample[1:])

    def on_person(self, msg):
        with self.lock:
            self.scorer.add_person(_stamp_s(msg.header), msg.pose.position.x,
                                   msg.pose.position.y)

    def on_bump(self, msg):
        try:
            bump = neato.bump_from_msg(msg)
        except (AttributeError, TypeError, ValueError) as err:   # must not end the judging
            rospy.logwarn_throttle(5.0, 'score: bump message refused: %s' % err)
            return
        with self.lock:
            self.scorer.add_bump(rospy.get_time(), neato.any_pressed(bump))

    def on_contact(self, msg):
        with self.lock:
            self.scorer.add_contact(rospy.get_time(), any(msg.data))

    def on_cmd(self, msg):
        with self.lock:
            self.scorer.add_cmd(rospy.get_time(), msg.linear.x, msg.angular.z)

    def figures_json(self):
        with self.lock:
            return json.dumps(self.scorer.figures(), sort_keys=True)

    def on_report(self, _request):
        return TriggerResponse(success=True, message=self.figures_json())

    def spin(self):
        while not ros_node.is_shutdown():
            self.pub.publish(String(data=self.figures_json()))
            try:
                rospy.sleep(self.params.period_s)
            except rospy.ROSTimeMovedBackwardsException:
                continue
            except rospy.ROSInterruptException:
                break

    def finish(self):
        if self._written:
            return
        self._written = True
        text = self.figures_json()
        rospy.loginfo('score: %s' % text)
        if self.params.result:
            path = os.path.abspath(os.path.expanduser(self.params.result))
            folder = os.path.dirname(path)
            if folder and not os.path.isdir(folder):
                os.makedirs(folder)
            with open(path, 'w') as f:
                f.write(text + '\n')


def main():
    def build():
        node = ScoreNode()
        return lambda: (node.spin(), node.finish())
    # ValueError, OSError: a world that cannot be loaded or read
    ros_node.run_node('score', build, refused=(ParamError, ValueError, OSError))
