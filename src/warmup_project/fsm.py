"""The finale: follow a person; when the bumper is hit, drive a square; then follow again.

A SMACH machine over the PersonFollow and DriveSquare controllers (imported and
reused, not copied):

    PERSON_FOLLOW --bumped--> DRIVE_SQUARE --square_done--> PERSON_FOLLOW
    either state  --preempted--> machine outcome 'preempted' (a shutdown)
    either state  --aborted-->   machine outcome 'aborted'   (a controller failed)

The robot stops (zero Twist) at every transition; the controllers' run() loops end
with one. While it draws the square it ignores the person and further bumps: only the
active controller's run() is looping. The square starts wherever the bump happened.

Topics: fsm/state (std_msgs/String, latched: the active state, then the machine's
outcome), fsm/markers (the state's name as text above the robot).
Params (read once):
  ~initial_state (default PERSON_FOLLOW)   PERSON_FOLLOW or DRIVE_SQUARE
  ~status_period_s (default 1.0)           how often the live status line is logged; 0 = never
  ~follow/...  PersonFollow's params (see controllers/person_follow.py), e.g. ~follow/follow_m
  ~square/...  DriveSquare's params (see controllers/drive_square.py), e.g. ~square/side_m
"""
import sys
import threading

import rospy
import smach
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from warmup_project import markers, ros_node
from warmup_project.controllers.base import ABORTED, BUMPED, DONE, PREEMPTED
from warmup_project.controllers.drive_square import DriveSquare
from warmup_project.controllers.io import RosIO
from warmup_project.controllers.person_follow import PersonFollow
from warmup_project.params import Param, read_params

PERSON_FOLLOW = 'PERSON_FOLLOW'
DRIVE_SQUARE = 'DRIVE_SQUARE'
STATES = (PERSON_FOLLOW, DRIVE_SQUARE)
SQUARE_DONE = 'square_done'

PARAMS = (
    Param('initial_state', PERSON_FOLLOW, 'the state the machine starts in', choices=STATES),
    Param('status_period_s', 1.0, 'live status line period, s; 0 = never', low=0.0),
)
STATE_TEXT_Z_M = 0.7       # the state's name floats this high above the robot
MARKER_FRAME = 'base_link'


class ControllerState(smach.State):
    """A SMACH state that resets a controller and runs it until it ends.

    outcomes maps the controller's run() results to this state's outcomes;
    'preempted' and 'aborted' are always possible.
    """

    def __init__(self, name, controller, outcomes, on_enter):
        smach.State.__init__(self, outcomes=sorted(set(outcomes.values()) |
                                                   {PREEMPTED, ABORTED}))
        self.name, self.controller, self.outcomes, self.on_enter = (
            name, controller, outcomes, on_enter)
        self.io = controller.io

    def execute(self, userdata):
        try:
            self.on_enter(self.name)
            self.controller.reset()
            result = self.controller.run(preempt=self.preempt_requested)
        except Exception as err:   # a controller's bug ends the machine, not the process
            rospy.logerr('fsm: %s failed: %r' % (self.name, err))
            self.controller.stop()
            return ABORTED
        self.controller.stop()
        if result == PREEMPTED or self.preempt_requested() or self.io.is_shutdown():
            self.service_preempt()
            return PREEMPTED
        if result not in self.outcomes:
            rospy.logerr('fsm: %s ended with an unexpected result %r' % (self.name, result))
            return ABORTED
        return self.outcomes[result]


class WarmupMachine(object):
    """Builds the controllers and the machine; publishes the state and a status line.

    io: the controllers' link to the world (controllers/io.py; RosIO by default, the
    evaluator's LockstepIO to run the machine without ROS)."""

    def __init__(self, params, io=None):
        self.params = params
        self.io = io if io is not None else RosIO()
        self.follow = PersonFollow(param_ns='~follow/', io=self.io)
        self.square = DriveSquare(param_ns='~square/', io=self.io)
        self.state = None
        self.finished = False       # run() has said the end state...
        self._end_lock = threading.Lock()   # ...against the shutdown hook saying PREEMPTED
        self.state_pub = self.io.publisher('fsm/state', String, latch=True)
        self.marker_pub = self.io.publisher('fsm/markers', MarkerArray, latch=True)
        self.machine = smach.StateMachine(outcomes=[PREEMPTED, ABORTED])
        with self.machine:
            smach.StateMachine.add(
                PERSON_FOLLOW,
                ControllerState(PERSON_FOLLOW, self.follow, {BUMPED: BUMPED}, self.entered),
                transitions={BUMPED: DRIVE_SQUARE, PREEMPTED: PREEMPTED, ABORTED: ABORTED})
            smach.StateMachine.add(
                DRIVE_SQUARE,
                ControllerState(DRIVE_SQUARE, self.square, {DONE: SQUARE_DONE}, self.entered),
                transitions={SQUARE_DONE: PERSON_FOLLOW, PREEMPTED: PREEMPTED,
                             ABORTED: ABORTED})
        self.machine.set_initial_state([params.initial_state])

    def entered(self, name):
        if self.state is not None:
            rospy.loginfo('fsm: %s -> %s' % (self.state, name))
        else:
            rospy.loginfo('fsm: starting in %s' % name)
        self.state = name
        self.publish_state(name)

    def publish_state(self, label):
        try:
            self.state_pub.publish(String(data=label))
            if self.marker_pub is None:         # nobody looks (the evaluator)
                return
            self.marker_pub.publish(markers.array([
                markers.text('fsm_state', 0, MARKER_FRAME, (0.0, 0.0), label, color='white',
                             z_m=STATE_TEXT_Z_M, frame_locked=True)]))
        except rospy.ROSException as err:   # rospy closed the topics: it is shutting down
            rospy.logdebug('fsm: state %s not published: %s' % (label, err))

    def status_line(self):
        """One line: the state and the active controller's status (the person's distance, or
        the square's progress)."""
        active = {PERSON_FOLLOW: self.follow, DRIVE_SQUARE: self.square}.get(self.state)
        status = getattr(active, 'status', None)
        return 'state %s%s' % (self.state, ' | ' + status() if status is not None else '')

    def on_shutdown(self):
        """ROS is shutting down (these hooks run while publishing still works): preempt the
        active state, stop the robot, and say the machine's end state now."""
        self.machine.request_preempt()
        self.follow.stop()
        self.square.stop()
        with self._end_lock:        # the end state said already: ABORTED stays the last word
            if not self.finished:
                self.publish_state(PREEMPTED.upper())

    def run(self):
        """Execute the machine until it ends; returns its outcome."""
        if self.params.status_period_s > 0:
            self.io.timer(self.params.status_period_s,
                          lambda: rospy.loginfo('fsm: ' + self.status_line()))
        self.io.on_shutdown(self.on_shutdown)
        # None when the machine ended between two states (a stop signal as one ended)
        outcome = self.machine.execute() or PREEMPTED
        self.follow.stop()
        self.square.stop()
        with self._end_lock:
            self.state = outcome.upper()
            self.finished = True
            self.publish_state(self.state)
        rospy.loginfo('fsm: machine finished with outcome %s' % outcome)
        return outcome


def plug_smach_into_ros():
    """What smach_ros does: ROS's shutdown check and loggers for the smach library."""
    smach.set_shutdown_check(ros_node.is_shutdown)
    smach.set_loggers(rospy.loginfo, rospy.logwarn, rospy.logdebug, rospy.logerr)


def main():
    def build():
        plug_smach_into_ros()
        return WarmupMachine(read_params(PARAMS, rospy.get_param)).run
    outcome = ros_node.run_node('fsm', build)
    sys.exit(0 if outcome == PREEMPTED else 1)
