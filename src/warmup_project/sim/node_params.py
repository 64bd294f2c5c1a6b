"""neato_sim's private parameters: the Param table, read once at start, and its checks.

PARAMS lists every parameter with its default and valid range (sim/node.py's docstring
says what each does); sim_params(getter) reads them through getter (rospy.get_param in
the node, a dict's get in a test) and checks what one parameter alone cannot: ~world is
not empty, ~clock_every divides the ticks between odometry messages. A bad value raises
params.ParamError naming the parameter and what it may be; the node logs it and exits.

No rospy here.
"""
import math

from warmup_project.params import Param, ParamError, read_params
from warmup_project.sim import faults as sim_faults
from warmup_project.sim import link, profiles
from warmup_project.sim.core import NO_RETURN_VALUES, ODOM_PERIOD_S, every, latency_ticks
from warmup_project.sim.laser import DROPOUT_MODELS

MAX_TICK_S = 0.05               # beyond this odometry would fall under 20 Hz
MAX_SPEED = 1000.0              # real-time factor; more is a typo
MAX_PACE_WAIT_S = 10.0          # a late driver is waited for at most this long, wall s
THE_PROFILES = ''               # no_return, dropouts: take the profile's
ODOM_START = (0.0, 0.0, 0.0)    # ~odom_start's default: x, y, yaw
MAX_SCAN_LATENCY_S = 1.0        # ~scan_latency_s: the recordings' is 0.2 to 0.4 s
MAX_SENSOR_PERIOD_S = 1.0       # ~sensor_period_s: the recordings' is 0.05 to 0.15 s


class ValueParam(Param):
    """A Param whose value is a list: read(raw) gives the value or raises ValueError saying
    what is wrong; want says what is wanted (the valid range of the message)."""

    def __init__(self, name, default, doc, read, want):
        Param.__init__(self, name, default, doc)
        self.read, self.want = read, want

    def valid_range(self):
        return self.want

    def convert(self, value, prefix=''):
        try:
            return self.read(value)
        except (TypeError, ValueError) as err:       # sim_faults.FaultError is a ValueError
            raise ParamError('%s%s: %s (want %s)' % (prefix, self.name, err, self.want))


class WholeParam(Param):
    """An integer Param that refuses true and false (Param would read them as 1 and 0)."""

    def convert(self, value, prefix=''):
        if isinstance(value, bool):
            raise ParamError('%s%s = %r: must be a whole number in %s'
                             % (prefix, self.name, value, self.valid_range()))
        return Param.convert(self, value, prefix)


def _to_pose(raw):
    """[x, y, yaw] (a list, or a string 'x, y, yaw') as a tuple of three finite floats."""
    try:
        values = [float(v) for v in (raw.replace(',', ' ').split() if isinstance(raw, str)
                                     else raw)]
    except (TypeError, ValueError):
        values = None
    if values is None or len(values) != len(ODOM_START) or \
            not all(math.isfinite(v) for v in values):
        raise ValueError('%r is not usable' % (raw,))
    return tuple(values)


# The private parameters, read in this order (sim/node.py's docstring says more of each)
PARAMS = (
    Param('world', 'room', 'a name from worlds/ or a path to a YAML world'),
    Param('speed', 1.0, 'real-time factor; 0 or negative = as fast as possible', high=MAX_SPEED),
    WholeParam('seed', 0, 'seed of every random draw', low=0),
    Param('noise', True, 'false: exact sensors (exact ranges, every beam returns, exact odometry)'),
    Param('profile', profiles.DEFAULT_PROFILE, 'what to imitate',
          choices=tuple(sorted(profiles.PROFILES))),
    Param('no_return', THE_PROFILES, "a missing beam reads 0.0 ('zero', the robot) or inf "
          "('inf'); '' = the profile's",
          choices=tuple(NO_RETURN_VALUES) + (THE_PROFILES,)),
    Param('cmd_timeout_s', 0.0, 'stop after this long without a command, sim s; 0 = never, '
          'like the driver',
          low=0.0),
    # low=0, not 0.0: the message reads (0, 0.05]
    Param('tick_s', 0.01, 'simulation step, sim s', low=0, high=MAX_TICK_S, low_open=True),
    WholeParam('clock_every', 1, 'publish /clock every this many ticks', low=1),
    Param('dropouts', THE_PROFILES, "missing beams: per_scan, surface (persistent, as on the "
          "robot) or none; '' = the profile's",
          choices=DROPOUT_MODELS + (THE_PROFILES,)),
    ValueParam('odom_start', ODOM_START, 'the odometry pose [x, y, yaw] at the start',
               _to_pose, 'a list [x, y, yaw] of finite numbers'),
    Param('stale_repeat', 0.0, "the share of a still robot's readings repeated",
          low=0.0, high=1.0),
    Param('link_delay_s', 0.0, 'the Wi-Fi link delay, sim s',
          low=0.0, high=sim_faults.MAX_LINK_DELAY_S),
    Param('link_loss', 0.0, 'the share of messages the link loses', low=0.0, high=link.MAX_LOSS),
    Param('scan_latency_s', 0.0, 'how long after its sweep a scan goes out, sim s',
          low=0.0, high=MAX_SCAN_LATENCY_S),
    Param('sensor_period_s', ODOM_PERIOD_S, 'odom, tf, bump, accel and encoders every this '
          'long, sim s',
          low=0.0, high=MAX_SENSOR_PERIOD_S, low_open=True),
    Param('pace_lag_s', 0.0, 'hold the clock when the latest command is older than '
          'this, sim s; 0 = never, like a real robot',
          low=0.0),
    Param('pace_wait_s', 0.5, 'the longest such hold, wall s',
          low=0.0, high=MAX_PACE_WAIT_S, low_open=True),
    ValueParam('faults', (), 'faults on a schedule', sim_faults.faults_from_param,
               'a list of {at_s >= 0, fault in %s, duration_s, arg}'
               % '|'.join(sorted(sim_faults.FAULTS))),
)


def sim_params(getter):
    """PARAMS read through getter (rospy.get_param), checked, as the dict SimCore and
    NeatoSim take ('' for the profile's is None); raises ParamError naming the bad one."""
    p = read_params(PARAMS, getter).as_dict()
    if not p['world']:
        raise ParamError('~world = %r: must be a world name or a YAML path' % p['world'])
    for name in ('no_return', 'dropouts'):
        p[name] = p[name] or None
    for period_s in (ODOM_PERIOD_S, p['sensor_period_s']):
        ticks = every(period_s, p['tick_s'])
        if ticks % p['clock_every']:
            raise ParamError('~clock_every = %d: must divide the %d ticks between odometry '
                             'messages' % (p['clock_every'], ticks))
    late_ticks = latency_ticks(p['scan_latency_s'], p['tick_s'])
    if late_ticks % p['clock_every']:
        # a late scan goes out between two /clock messages: stamped in every node's future
        raise ParamError('~clock_every = %d: must divide the %d ticks of ~scan_latency_s'
                         % (p['clock_every'], late_ticks))
    return p
