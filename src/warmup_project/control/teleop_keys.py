"""Keyboard teleop as a pure state machine: keys in, (linear, angular) out.

    u i o      i forward, , back, j / l turn on the spot,
    j k l      u o m . forward or back while turning, k or space: stop
    m , .      q / z  all speeds up / down 10 %, w / x linear only, e / c angular only
               Ctrl-C or Esc: quit (the robot stops)

The robot keeps the last motion until another key (or the optional key timeout).
"""
from warmup_project import neato

# key -> (linear direction, angular direction)
MOVES = {
    'i': (1, 0), ',': (-1, 0), 'j': (0, 1), 'l': (0, -1),
    'u': (1, 1), 'o': (1, -1), 'm': (-1, -1), '.': (-1, 1),
    'k': (0, 0), ' ': (0, 0),
}
# key -> (linear factor, angular factor)
SPEED_STEPS = {
    'q': (1.1, 1.1), 'z': (0.9, 0.9),
    'w': (1.1, 1.0), 'x': (0.9, 1.0),
    'e': (1.0, 1.1), 'c': (1.0, 0.9),
}
QUIT_KEYS = ('\x03', '\x1b')   # Ctrl-C, Esc
MIN_SPEED_FRACTION = 0.05      # speed steps never go below this share of the limit

HELP = __doc__.split('\n\n')[1]


class TeleopKeys(object):
    """Holds the speeds and the current motion; apply(key) updates them."""

    def __init__(self, linear_mps, angular_radps, max_linear_mps=neato.MAX_LINEAR_MPS,
                 max_angular_radps=neato.MAX_ANGULAR_RADPS):
        self.max_linear_mps, self.max_angular_radps = max_linear_mps, max_angular_radps
        self.linear_mps = min(linear_mps, max_linear_mps)
        self.angular_radps = min(angular_radps, max_angular_radps)
        self.direction = (0, 0)
        self.quit = False

    def apply(self, key):
        """Take one key; returns True if it meant something."""
        if key in QUIT_KEYS:
            self.quit = True
            self.direction = (0, 0)
        elif key in MOVES:
            self.direction = MOVES[key]
        elif key in SPEED_STEPS:
            fl, fa = SPEED_STEPS[key]
            self.linear_mps = self._step(self.linear_mps, fl, self.max_linear_mps)
            self.angular_radps = self._step(self.angular_radps, fa, self.max_angular_radps)
        else:
            return False
        return True

    def stop(self):
        self.direction = (0, 0)

    @staticmethod
    def _step(value, factor, limit):
        return min(limit, max(MIN_SPEED_FRACTION * limit, value * factor))

    def command(self):
        """(linear_mps, angular_radps) for the current motion."""
        return (self.direction[0] * self.linear_mps, self.direction[1] * self.angular_radps)

    def status(self):
        return 'speed %.2f m/s, turn %.2f rad/s, moving %s' % (
            self.linear_mps, self.angular_radps, self.command())
