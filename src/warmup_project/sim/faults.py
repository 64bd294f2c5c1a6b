"""Fault injection for neato_sim: a schedule of faults and what each does to a message. Pure.

Faults come from two places, both fed into one FaultSchedule:
  - the topic `sim/fault` (std_msgs/String), one command per message:
        NAME [DURATION_S] [ARG]        e.g. "laser_blind 3.0", "laser_nan 2 0.8",
                                            "odom_jump - 0.5", "bump_stuck 10 2"
        clear                          ends every fault at once: the active ones and those
                                       of ~faults not started yet
    '-' (or an omitted field) takes the fault's default; a fault starts when it arrives;
  - the `~faults` param: a list of {at_s, fault, duration_s, arg} (the last two optional),
    each started at sim time at_s.

Times are the simulator's own monotonic sim time (its tick count), which is the published
/clock except after a clock_back. DURATION_S is sim seconds, except for clock_stop (wall s).

    name           default DURATION_S / ARG   what it does
    laser_blind    3.0 / -                     every beam missing (reads the sim's no-return value)
    laser_nan      3.0 / 0.5                   a share ARG of the beams NaN, the rest as they are
    laser_inf      3.0 / 0.5                   a share ARG of the beams +inf
    laser_short    3.0 / 360                   a scan of ARG beams (360 or 36, any 2..360) over
                                               the full turn, angle fields consistent with it
    laser_frozen   3.0 / -                     no scan published at all
    laser_frame    3.0 / laser_link            scans in frame ARG (a frame with no TF)
    odom_spike     instant / 0.08              the next odometry message (and its TF) off by ARG m
                                               sideways, like the recordings' spikes
    odom_jump      instant / 0.3               the odometry frame jumps ARG m (lasting, forward)
    odom_reset     instant / -                 odometry to zero, as the driver's reset_odom
    odom_bad_quat  2.0 / 2.0                   odometry quaternions of norm ARG for the first half
                                               of the duration, NaN for the second (TF stays clean)
    clock_back     instant / 10.0              the published clock goes back ARG s (not below one
                                               tick), as a simulator reset of time would do
    clock_stop     2.0 / -                     the clock (and the world) stops for DURATION_S wall s
    bump_stuck     10.0 / 0                    switch ARG (0 leftFront, 1 leftSide, 2 rightFront,
                                               3 rightSide) reads pressed
    bump_chatter   3.0 / 0.1                   both front switches toggle every ARG sim s
    link_bad       10.0 / 0.15                 the Wi-Fi link: scans, odometry, bump and commands
                                               arrive ARG s late, and LINK_FAULT_LOSS of them are
                                               lost, in bursts (sim/link.py)

Instant faults take no duration (a given one is ignored). A command that cannot be read
raises FaultError (the node logs it and carries on).
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import quaternion_from_yaw

INSTANT = 0.0


class FaultError(ValueError):
    """A fault command or schedule entry that cannot be read."""


Spec = namedtuple('Spec', 'duration_s arg kind instant')

_LASER, _ODOM, _CLOCK, _BUMP, _LINK = 'laser', 'odom', 'clock', 'bump', 'link'
FAULTS = {
    'laser_blind': Spec(3.0, None, _LASER, False),
    'laser_nan': Spec(3.0, 0.5, _LASER, False),
    'laser_inf': Spec(3.0, 0.5, _LASER, False),
    'laser_short': Spec(3.0, 360, _LASER, False),
    'laser_frozen': Spec(3.0, None, _LASER, False),
    'laser_frame': Spec(3.0, 'laser_link', _LASER, False),
    'odom_spike': Spec(INSTANT, 0.08, _ODOM, True),
    'odom_jump': Spec(INSTANT, 0.3, _ODOM, True),
    'odom_reset': Spec(INSTANT, None, _ODOM, True),
    'odom_bad_quat': Spec(2.0, 2.0, _ODOM, False),
    'clock_back': Spec(INSTANT, 10.0, _CLOCK, True),
    'clock_stop': Spec(2.0, None, _CLOCK, True),     # instant in sim time: the sim pauses
    'bump_stuck': Spec(10.0, 0, _BUMP, False),
    'bump_chatter': Spec(3.0, 0.1, _BUMP, False),
    # the Wi-Fi link: every message both ways arg s late, LINK_FAULT_LOSS of them lost in bursts
    'link_bad': Spec(10.0, 0.15, _LINK, False),
}
LINK_FAULT_LOSS = 0.1
MIN_CHATTER_PERIOD_S = 0.01     # bump_chatter toggles no faster than the simulator ticks
MAX_LINK_DELAY_S = 5.0
CLEAR = 'clear'
DEFAULT = '-'
MAX_DURATION_S = 3600.0
MIN_SHORT_BEAMS, MAX_SHORT_BEAMS = 2, 360
SWITCHES = 4
MAX_OFFSET_M = 100.0
MAX_CLOCK_BACK_S = 1e6
MAX_QUAT_NORM = 1e6


class Fault(namedtuple('Fault', 'name start_s duration_s arg')):
    """One fault: active over [start_s, start_s + duration_s) of the sim's own time."""

    @property
    def end_s(self):
        return self.start_s + self.duration_s

    @property
    def instant(self):
        return FAULTS[self.name].instant

    def describe(self):
        spec = FAULTS[self.name]
        parts = [self.name]
        if not spec.instant or self.name == 'clock_stop':
            parts.append('%g s' % self.duration_s)
        if self.arg is not None:
            parts.append(str(self.arg))
        return ' '.join(parts)


def _check_arg(name, arg):
    """The fault's argument, converted and range-checked; raises FaultError."""
    spec = FAULTS[name]
    if arg is None or arg == DEFAULT:
        return spec.arg
    if name == 'laser_frame':
        arg = str(arg).strip()
        if not arg:
            raise FaultError('laser_frame: the frame name is empty')
        return arg
    if spec.arg is None:
        raise FaultError('%s takes no argument (got %r)' % (name, arg))
    try:
        value = float(arg)
    except (TypeError, ValueError):
        raise FaultError('%s: argument %r is not a number' % (name, arg))
    if not math.isfinite(value):
        raise FaultError('%s: argument %r is not finite' % (name, arg))
    if name in ('laser_nan', 'laser_inf'):
        if not 0.0 <= value <= 1.0:
            raise FaultError('%s: share %r out of range [0, 1]' % (name, arg))
        return value
    if name in ('laser_short', 'bump_stuck'):
        if value != int(value):
            raise FaultError('%s: argument %r must be a whole number' % (name, arg))
        value = int(value)
        low, high = ((MIN_SHORT_BEAMS, MAX_SHORT_BEAMS) if name == 'laser_short'
                     else (0, SWITCHES - 1))
        if not low <= value <= high:
            raise FaultError('%s: argument %r out of range [%d, %d]' % (name, arg, low, high))
        return value
    if name in ('odom_spike', 'odom_jump'):
        if abs(value) > MAX_OFFSET_M:
            raise FaultError('%s: offset %r m out of range [-%g, %g]'
                             % (name, arg, MAX_OFFSET_M, MAX_OFFSET_M))
        return value
    if name == 'clock_back':
        if not 0.0 < value <= MAX_CLOCK_BACK_S:
            raise FaultError('clock_back: %r s out of range (0, %g]' % (arg, MAX_CLOCK_BACK_S))
        return value
    if name == 'odom_bad_quat':
        if not 0.0 <= value <= MAX_QUAT_NORM:
            raise FaultError('odom_bad_quat: norm %r out of range [0, %g]' % (arg, MAX_QUAT_NORM))
        return value
    if name == 'link_bad':
        if not 0.0 <= value <= MAX_LINK_DELAY_S:
            raise FaultError('link_bad: delay %r s out of range [0, %g]' % (arg, MAX_LINK_DELAY_S))
        return value
    if name == 'bump_chatter':
        if not value >= MIN_CHATTER_PERIOD_S:
            raise FaultError('bump_chatter: period %r s must be at least %g s (a tick)'
                             % (arg, MIN_CHATTER_PERIOD_S))
        return value
    raise FaultError('%s: unexpected argument %r' % (name, arg))     # pragma: no cover


def make_fault(name, start_s, duration_s=None, arg=None):
    """A checked Fault; raises FaultError naming what is wrong."""
    if name not in FAULTS:
        raise FaultError('unknown fault %r (known: %s)' % (name, ', '.join(sorted(FAULTS))))
    spec = FAULTS[name]
    try:
        start_s = float(start_s)
    except (TypeError, ValueError):
        raise FaultError('%s: start time %r is not a number' % (name, start_s))
    if not math.isfinite(start_s) or start_s < 0.0:
        raise FaultError('%s: start time %r must be finite and >= 0' % (name, start_s))
    if spec.instant and name != 'clock_stop':
        duration_s = INSTANT
    elif duration_s is None or duration_s == DEFAULT:
        duration_s = spec.duration_s
    else:
        try:
            duration_s = float(duration_s)
        except (TypeError, ValueError):
            raise FaultError('%s: duration %r is not a number' % (name, duration_s))
        if not (math.isfinite(duration_s) and 0.0 < duration_s <= MAX_DURATION_S):
            raise FaultError('%s: duration %r s out of range (0, %g]'
                             % (name, duration_s, MAX_DURATION_S))
    return Fault(name, start_s, duration_s, _check_arg(name, arg))


def parse_command(text):
    """'NAME [DURATION_S] [ARG]' -> (name, duration_s or None, arg or None); 'clear' -> (CLEAR,
    None, None). Raises FaultError."""
    if not isinstance(text, str):
        raise FaultError('a fault command is a string, got %r' % (text,))
    words = text.split()
    if not words:
        raise FaultError('empty fault command (want NAME [DURATION_S] [ARG])')
    if len(words) > 3:
        raise FaultError('%r: too many words (want NAME [DURATION_S] [ARG])' % text)
    name = words[0].lower()
    if name == CLEAR:
        if len(words) > 1:
            raise FaultError("'clear' takes nothing after it")
        return CLEAR, None, None
    if name not in FAULTS:
        raise FaultError('unknown fault %r (known: %s, clear)' % (name, ', '.join(sorted(FAULTS))))
    duration = words[1] if len(words) > 1 else None
    arg = words[2] if len(words) > 2 else None
    return name, duration, arg


def faults_from_param(entries):
    """The `~faults` param (a list of dicts at_s, fault, duration_s?, arg?) as Faults."""
    if entries is None:
        return []
    if not isinstance(entries, (list, tuple)):
        raise FaultError('~faults must be a list of {at_s, fault, duration_s, arg}, got %r'
                         % (entries,))
    out = []
    for i, e in enumerate(entries):
        if not isinstance(e, dict) or 'fault' not in e or 'at_s' not in e:
            raise FaultError('~faults[%d] = %r: want a dict with at_s and fault' % (i, e))
        unknown = set(e) - {'at_s', 'fault', 'duration_s', 'arg'}
        if unknown:
            raise FaultError('~faults[%d]: unknown keys %s' % (i, sorted(unknown)))
        try:
            out.append(make_fault(str(e['fault']), e['at_s'], e.get('duration_s'), e.get('arg')))
        except FaultError as err:
            raise FaultError('~faults[%d]: %s' % (i, err))
    return out


class FaultSchedule(object):
    """Which faults are active when, and the one-shot events due.

        s = FaultSchedule(faults_from_param(...))
        s.command(now_s, 'laser_blind 3')     # from sim/fault
        started = s.update(now_s)             # every tick: the faults that started now
        s.active('laser_blind')               # the active Fault of that name, or None
    Instant faults appear once in update()'s result and are then gone.
    """

    def __init__(self, faults=()):
        self.pending = sorted(faults, key=lambda f: f.start_s)
        self.running = []
        self.spike_m = None       # an odom_spike waiting for the next odometry message
        self.changed = True       # the set of active faults changed since the last look

    def add(self, fault):
        self.pending.append(fault)
        self.pending.sort(key=lambda f: f.start_s)

    def command(self, now_s, text):
        """Apply one sim/fault command at now_s; returns the Fault (or CLEAR)."""
        name, duration, arg = parse_command(text)
        if name == CLEAR:
            self.clear()
            return CLEAR
        fault = make_fault(name, now_s, duration, arg)
        self.add(fault)
        return fault

    def clear(self):
        self.pending = []
        self.running = []
        self.spike_m = None
        self.changed = True

    def update(self, now_s):
        """Start the faults due by now_s and end the expired ones; returns those started."""
        started = []
        while self.pending and self.pending[0].start_s <= now_s:
            f = self.pending.pop(0)
            started.append(f)
            if f.name == 'odom_spike':
                self.spike_m = f.arg
            if not f.instant:
                self.running = [r for r in self.running if r.name != f.name] + [f]
            self.changed = True
        still = [f for f in self.running if now_s < f.end_s]
        if len(still) != len(self.running):
            self.changed = True
        self.running = still
        return started

    def active(self, name):
        for f in self.running:
            if f.name == name:
                return f
        return None

    def active_names(self):
        return sorted(f.name for f in self.running)

    def any_active(self, kind):
        return any(FAULTS[f.name].kind == kind for f in self.running)

    def take_spike(self):
        """The pending odom_spike's offset (m) once, for the next odometry message; else None."""
        spike, self.spike_m = self.spike_m, None
        return spike

    def describe(self):
        return ', '.join(f.describe() for f in self.running) or 'none'


# --- what the active faults do to each message ------------------------------------------------

ScanOut = namedtuple('ScanOut', 'ranges angle_min angle_max angle_increment frame_id')


def corrupt_scan(schedule, ranges, angle_min_rad, angle_increment_rad, frame_id, no_return,
                 rng):
    """The scan to publish under the active laser faults, or None (laser_frozen).

    ranges: the true scan (numpy array, N beams over the full turn, the last repeating the
    first); returns ScanOut with a new ranges array and consistent angle fields.
    """
    if schedule.active('laser_frozen'):
        return None
    r = np.array(ranges, dtype=float)
    n = r.size
    a_min, inc = float(angle_min_rad), float(angle_increment_rad)
    f = schedule.active('laser_short')
    if f is not None:
        beams = f.arg
        full_turn = inc * (n - 1)               # the true scan spans the whole turn
        step = full_turn / beams
        # nearest true beam to each of the short scan's bearings
        idx = np.rint(np.arange(beams) * step / inc).astype(int) % max(n - 1, 1)
        r, inc = r[idx], step
        n = beams
    if schedule.active('laser_blind'):
        r[:] = no_return
    for name, value in (('laser_nan', math.nan), ('laser_inf', math.inf)):
        f = schedule.active(name)
        if f is not None and f.arg > 0.0 and n:
            k = int(round(f.arg * n))
            r[rng.choice(n, size=k, replace=False)] = value
    f = schedule.active('laser_frame')
    frame = f.arg if f is not None else frame_id
    return ScanOut(r, a_min, a_min + inc * (n - 1), inc, frame)


def odom_message_fields(schedule, now_s, pose):
    """(x, y, (qx, qy, qz, qw)) to publish for the odometry pose (x, y, yaw) now, and whether
    the TF may carry it (False while the quaternion is bad).

    Consumes a pending odom_spike: the message is moved arg m to the robot's left.
    """
    x, y, yaw = pose
    spike = schedule.take_spike()
    if spike is not None:
        x -= spike * math.sin(yaw)
        y += spike * math.cos(yaw)
    q = quaternion_from_yaw(yaw)
    tf_ok = True
    f = schedule.active('odom_bad_quat')
    if f is not None:
        tf_ok = False
        if now_s < f.start_s + 0.5 * f.duration_s:
            q = tuple(f.arg * c for c in q)
        else:
            q = (math.nan,) * 4
    return (x, y, q), tf_ok


def jumped_pose(pose, offset_m):
    """The odometry pose after the frame jumped offset_m along the robot's heading."""
    x, y, yaw = pose
    return x + offset_m * math.cos(yaw), y + offset_m * math.sin(yaw), yaw


def corrupt_bump(schedule, now_s, switches):
    """The four switches to publish (tuple of bool) under the active bump faults."""
    out = [bool(s) for s in switches]
    f = schedule.active('bump_stuck')
    if f is not None:
        out[f.arg] = True
    f = schedule.active('bump_chatter')
    if f is not None:
        phase = int(math.floor((now_s - f.start_s) / f.arg))
        if phase % 2 == 0:
            out[0] = out[2] = True
    return tuple(out)


def clock_back_ticks(fault, ticks_published, tick_s):
    """How many ticks the published clock goes back for a clock_back fault (keeps >= 1 tick)."""
    back = int(round(fault.arg / tick_s))
    return max(0, min(back, ticks_published - 1))
