"""The lockstep runner: the real controllers against the simulator's core, in one thread.

No master, no sockets, no threads. The very same controller objects that run under ROS
(their on_* callbacks fed real message objects, their step(), their params) are built
with a LockstepIO instead of RosIO. Their run() loop is unchanged: its rate.sleep() is
where the world moves, tick by tick, the messages of each tick handed straight to the
subscribed callbacks; the commands they publish go through cmd_guard's logic
(guard.CommandGuard) into the simulator; the scorer (score.Scorer) gets the ground truth,
exactly what score_node would. A scene and a seed give the same figures every time.

    runner = Lockstep(world, sim_params={'seed': 3}, duration_s=60.0)
    ctl = WallFollow(io=runner.io, overrides={'distance_m': 0.5})
    outcome = runner.run(ctl.run)          # run() returns when its outcome comes or time is up
    runner.scorer.figures()

Sim time is the clock every callback sees (the published stamp, as /clock would carry).
"""
import logging
import math

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Path

from warmup_project import neato, score
from warmup_project.guard import CommandGuard, STOP
from warmup_project.sim.core import SimCore

GUARD_RATE_HZ = 20.0            # cmd_guard's ~rate_hz default
GUARD_TIMEOUT_S = 0.5           # its ~timeout_s default
# what the controllers and the scorer read: nothing else is built
WANTED = frozenset(('odom', 'scan', 'bump', 'sim/ground_truth', 'sim/person', 'sim/contact'))
TIME_EPS_S = 1e-9
# published for rviz alone (obstacle_avoid's planner: its grid and path): like markers, not kept
VIEW_ONLY_TYPES = (OccupancyGrid, Path)


class _Subscription(object):
    def __init__(self, registry, topic, callback):
        self.registry, self.topic, self.callback = registry, topic, callback
        registry.setdefault(topic, []).append(callback)

    def unregister(self):
        callbacks = self.registry.get(self.topic, [])
        if self.callback in callbacks:
            callbacks.remove(self.callback)


class _Publisher(object):
    def __init__(self, deliver):
        self.deliver = deliver

    def publish(self, msg):
        self.deliver(msg)


class _Rate(object):
    """rospy.Rate's pacing on the lockstep clock: sleep() steps the world to the next period."""

    def __init__(self, runner, hz):
        self.runner, self.period_s = runner, 1.0 / hz
        self.next_s = runner.now_s() + self.period_s

    def sleep(self):
        now = self.runner.now_s()
        if self.next_s < now - self.period_s:    # far behind (a clock jump): start afresh
            self.next_s = now
        self.runner.advance_to(self.next_s)
        self.next_s += self.period_s


class LockstepIO(object):
    """What a controller is given instead of RosIO (the same interface, controllers/io.py)."""

    def __init__(self, runner, params=None):
        self.runner = runner
        self.params = dict(params or {})
        self.published = {}         # topic -> [(t_s, message)] of what was published on it

    def now_s(self):
        return self.runner.now_s()

    def rate(self, hz):
        return _Rate(self.runner, hz)

    def is_shutdown(self):
        return self.runner.over

    def on_shutdown(self, fn):
        self.runner.shutdown_hooks.append(fn)

    def get_param(self, name, default):
        return self.params.get(name, default)

    def publisher(self, topic, msg_type, latch=False):
        if topic.endswith('markers') or msg_type in VIEW_ONLY_TYPES:
            return None             # nobody looks: drawing is skipped
        if msg_type is Twist:
            return _Publisher(lambda msg: self.runner.command(msg.linear.x, msg.angular.z))
        return _Publisher(lambda msg: self.published.setdefault(topic, []).append(
            (self.now_s(), msg)))

    def subscribe(self, topic, msg_type, callback):
        return _Subscription(self.runner.subscribers, topic, callback)

    def timer(self, period_s, fn):
        return None                 # status lines: nobody reads them here

    def listen_tf(self):
        pass

    def transform(self, target_frame, source_frame):
        """The simulator's static tree: base_link -> its laser frame, nothing else."""
        if target_frame == neato.BASE_FRAME and source_frame == self.runner.core.laser_frame:
            return neato.LASER_POSE
        return None


class Lockstep(object):
    """One episode: a SimCore, the guard, the scorer, and the controllers' subscriptions.

    world: a world_geometry.World; sim_params: SimCore's (seed, noise, no_return, faults, tick_s);
    duration_s: when is_shutdown() turns true; guard: put cmd_guard's logic in between;
    score_config: a score.ScoreConfig (default: task 'any' in this world);
    events: [(t_s, fn(runner))] called once sim time reaches t_s (a bump press, a fault);
    probes: [fn(runner)] called after every tick's messages (for figures a scene adds).
    params: the '~name' values the controllers read (a dict).
    """

    def __init__(self, world, sim_params=None, duration_s=60.0, guard=True, score_config=None,
                 events=(), probes=(), params=None):
        self.core = SimCore(sim_params or {}, world, log=self._log)
        self.world = world
        self.duration_s = duration_s
        self.guard = CommandGuard(GUARD_TIMEOUT_S) if guard else None
        self.guard_every = max(1, int(round(1.0 / (GUARD_RATE_HZ * self.core.tick_s))))
        self.scorer = score.Scorer(score_config or score.ScoreConfig(
            segments=world.segments, obstacles=world.obstacles,
            start_pose=tuple(world.robot_start)))
        self.events = sorted(events, key=lambda e: e[0])
        self.probes = list(probes)
        self.subscribers = {}
        self.shutdown_hooks = []
        self.over = False
        self.commands = 0
        self.log_lines = []
        self.io = LockstepIO(self, params)
        self._last_truth_t = None

    def _log(self, level, text):
        if level == 'warn':
            self.log_lines.append(text)

    # --- the clock ---

    def now_s(self):
        return self.core.published_s()

    def advance_to(self, t_s):
        """Step the world until sim time reaches t_s, or the episode is over."""
        while not self.over and self.core.published_s() < t_s - TIME_EPS_S:
            self.tick()

    def tick(self):
        core = self.core
        while self.events and self.events[0][0] <= core.now_s + TIME_EPS_S:
            _, fn = self.events.pop(0)
            fn(self)
        for topic, msg in core.step(WANTED):
            self.deliver(topic, msg)
        if self.guard is not None and core.ticks % self.guard_every == 0:
            if self.guard.on_tick(self.now_s()) is not None:
                core.cmd_vel(*STOP)
        for probe in self.probes:
            probe(self)
        if core.now_s >= self.duration_s - TIME_EPS_S:
            self.finish()

    def finish(self):
        if not self.over:
            self.over = True
            for fn in self.shutdown_hooks:
                fn()

    # --- messages ---

    def deliver(self, topic, msg):
        if topic == 'sim/ground_truth':
            self.scorer.add_pose(*score.pose_sample(msg))
        elif topic == 'sim/person':
            self.scorer.add_person(msg.header.stamp.to_sec(), msg.pose.position.x,
                                   msg.pose.position.y)
        elif topic == 'sim/contact':
            self.scorer.add_contact(self.now_s(), any(msg.data))     # the whole body, rear too
        elif topic == 'bump':
            bump = neato.bump_from_msg(msg)
            self.scorer.add_bump(self.now_s(), neato.any_pressed(bump))
            if self.guard is not None:
                out = self.guard.on_bump(bump)
                if out is not None:
                    self.core.cmd_vel(*out)
        for callback in list(self.subscribers.get(topic, ())):
            callback(msg)

    def command(self, linear_mps, angular_radps):
        """A controller's Twist: through the guard (if any) into the simulator."""
        self.commands += 1
        if self.over:
            return
        self.scorer.add_cmd(self.now_s(), linear_mps, angular_radps)
        if self.guard is not None:
            (linear_mps, angular_radps), _ = self.guard.on_command(self.now_s(), linear_mps,
                                                                    angular_radps)
        if math.isfinite(linear_mps) and math.isfinite(angular_radps):
            self.core.cmd_vel(linear_mps, angular_radps)

    # --- the episode ---

    def run(self, body):
        """Call body() (a controller's run, or a machine's execute) until it returns, then let
        the world run to the episode's end with the last command the guard let through
        (a stopped robot stays put: the figures cover the whole episode). Returns body's
        result."""
        result = body()
        self.core.cmd_vel(*STOP)
        return result

    def run_out(self):
        """Step the world to the end of the episode (after the behaviour ended early)."""
        while not self.over:
            self.tick()


def quiet_ros_logging():
    """Ready rospy's logging for a process with no node. Its throttled loggers read
    rospy's clock, which must be initialised (it then reads the wall clock: harmless, the
    lines are not shown); and they print warnings to stderr even without a node: hundreds
    of lockstep episodes would bury the summary. Errors still show."""
    rospy.rostime.set_rostime_initialized(True)
    for name in ('rosout', 'rospy'):
        logging.getLogger(name).setLevel(logging.ERROR)
