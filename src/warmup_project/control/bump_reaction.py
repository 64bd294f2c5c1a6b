"""The bump reflex every behaviour that reacts to a bump shares: back off, then turn away.

`BumpReaction` is the reflex for the bump switches: back off for backoff_s, then turn away from
the pressed side for turn_s. It is a small state machine on the time the caller passes in.
Switches that still read pressed stuck_s after the first press, through the reflex's back-offs
and turns, are taken as stuck (a real Neato's switch stayed pressed for 10 s in one recording):
the reflex then ignores them, instead of backing off and turning on and on, until the caller
reports them released, and the robot goes on by its laser. (A real contact that two
reflexes did not free is left to the potential field, which pushes away from what the laser
sees; cmd_guard still refuses forward motion while a front switch reads pressed.)
A behaviour that only backs off (wall following) gives turn_s 0. Pure: no rospy; the caller
passes the time in.
"""

BACKOFF_S = 0.6                # bump reaction: how long to back off
BACKOFF_MPS = 0.15             # ... at this speed
BUMP_TURN_S = 0.8              # then how long to turn away
BUMP_TURN_RADPS = 1.5          # ... at this rate
BUMP_STUCK_S = 3.0             # pressed this long through two reactions: a stuck switch


class BumpReaction(object):
    """Back off, then turn away from the pressed side; command(now_s) -> (v, w) or None."""

    BACKOFF, TURN = 'backoff', 'turn'

    def __init__(self, backoff_s=BACKOFF_S, backoff_mps=BACKOFF_MPS, turn_s=BUMP_TURN_S,
                 turn_radps=BUMP_TURN_RADPS, stuck_s=BUMP_STUCK_S):
        self.backoff_s = backoff_s
        self.backoff_mps = backoff_mps
        self.turn_s = turn_s
        self.turn_radps = turn_radps
        self.stuck_s = stuck_s
        self.reset()

    def reset(self):
        self.start_s = None
        self.turn_sign = 0
        self.count = 0
        self.pressed_since_s = None   # the first press not followed by a release

    def release(self):
        """The switches read released: a new press is a new contact."""
        self.pressed_since_s = None

    def stuck(self, now_s):
        """True when the switches have read pressed for stuck_s without a release."""
        return self.pressed_since_s is not None and self.stuck_s > 0.0 and \
            now_s - self.pressed_since_s >= self.stuck_s

    @staticmethod
    def turn_away(bump, free_side=1):
        """+1 (left) or -1 (right): away from the pressed side; free_side when both or neither."""
        left = bool(bump.left_front or bump.left_side)
        right = bool(bump.right_front or bump.right_side)
        if left and not right:
            return -1
        if right and not left:
            return 1
        return 1 if free_side >= 0 else -1

    def phase(self, now_s):
        """BACKOFF, TURN or None (idle) at now_s."""
        if self.start_s is None:
            return None
        t = now_s - self.start_s
        if t < 0.0 or t >= self.backoff_s + self.turn_s:
            return None
        return self.BACKOFF if t < self.backoff_s else self.TURN

    def trigger(self, now_s, bump, free_side=1):
        """Start (or restart) the reaction for a pressed bump; ignored while already backing off."""
        if self.pressed_since_s is None or now_s < self.pressed_since_s:
            self.pressed_since_s = now_s
        if self.phase(now_s) == self.BACKOFF or self.stuck(now_s):
            return
        self.start_s = now_s
        self.turn_sign = self.turn_away(bump, free_side)
        self.count += 1

    def command(self, now_s):
        """(v, w) while reacting; None when idle, or when the switches are stuck."""
        if self.stuck(now_s):
            self.start_s = None
            return None
        p = self.phase(now_s)
        if p is None:
            self.start_s = None
            return None
        if p == self.BACKOFF:
            return -self.backoff_mps, 0.0
        return 0.0, self.turn_sign * self.turn_radps
