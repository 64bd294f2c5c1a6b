"""The command watchdog's logic: what reaches the robot, given what the controllers send.

A real Neato keeps executing its last command until it is told otherwise, so a
controller killed with SIGKILL would leave it driving. The guard sits between the
controllers and the robot and:
  - forwards each command, clamped to the robot's limits (the driver's wheel arithmetic);
  - refuses non-finite commands (a stop instead);
  - sends a stop when no command has come for timeout_s;
  - stops forward motion while a front bump switch is pressed (backing off stays allowed).
Pure: times are plain seconds, commands plain (linear, angular) pairs.
"""
import math

from warmup_project import neato

STOP = (0.0, 0.0)


class CommandGuard(object):
    def __init__(self, timeout_s, max_linear_mps=neato.MAX_LINEAR_MPS,
                 max_angular_radps=neato.MAX_ANGULAR_RADPS):
        self.timeout_s = timeout_s
        self.max_linear_mps, self.max_angular_radps = max_linear_mps, max_angular_radps
        self.last_command = STOP
        self.last_command_s = None
        self.front_pressed = False
        self.timed_out = True       # nothing to forward until a first command

    def on_command(self, now_s, linear_mps, angular_radps):
        """Take a controller's command; returns (command to send, why it was changed or None)."""
        why = None
        if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
            why = 'non-finite command (%r, %r): stop' % (linear_mps, angular_radps)
            linear_mps, angular_radps = STOP
        self.last_command = (linear_mps, angular_radps)
        self.last_command_s = now_s
        self.timed_out = False
        out, limit_why = self._limit(self.last_command)
        return out, why or limit_why

    def on_bump(self, bump):
        """Take the bump switches; returns a command to send now if the bump changes it."""
        was = self.front_pressed
        self.front_pressed = neato.front_pressed(bump)
        if self.front_pressed and not was and not self.timed_out:
            return self._limit(self.last_command)[0]
        return None

    def on_tick(self, now_s):
        """Call periodically; returns STOP once when the commands stop coming, else None."""
        if self.timed_out or self.last_command_s is None:
            return None
        if now_s < self.last_command_s:      # time moved backwards: restart the wait
            self.last_command_s = now_s
        if now_s - self.last_command_s > self.timeout_s:
            self.timed_out = True
            self.last_command = STOP
            return STOP
        return None

    def _limit(self, command):
        v, w = neato.clamp_twist(command[0], command[1], self.max_linear_mps,
                                 self.max_angular_radps)
        why = None
        if self.front_pressed and v > 0.0:
            v, why = 0.0, 'front bumper pressed: forward motion stopped'
        return (v, w), why
