"""Teleop: drive the Neato from the keyboard of the terminal the node runs in.

Params (read once):
  ~linear_mps (default 0.2)      forward speed at start
  ~angular_radps (default 1.0)   turn rate at start
  ~key_timeout_s (default 0)     stop when no key came for this long; 0 = keep the last motion
plus the common ones of controllers/base.py. The terminal is put in raw mode while
it runs and restored on exit; a zero Twist is sent on exit, however it ends (Ctrl-C, Esc, the
terminal closed, a kill). Arrow and Alt+key presses are ignored (they begin with Esc).
"""
import os
import select
import sys
import termios
import tty

import rospy

from warmup_project import neato
from warmup_project.control.teleop_keys import HELP, QUIT_KEYS, TeleopKeys
from warmup_project.controllers.base import ABORTED, Controller, DONE, run_node
from warmup_project.params import Param


ESC = b'\x1b'
ESCAPE_WAIT_S = 0.03    # the rest of an escape sequence (an arrow key) comes within this
ESCAPE_MAX_BYTES = 16   # and is this long at most (read and dropped, and nothing after it)


class Teleop(Controller):
    NAME = 'teleop'
    NEEDS = ()       # a person is watching: no sensor has to be fresh
    PARAMS = (
        Param('linear_mps', 0.2, 'forward speed at start, m/s', low=0.0,
              high=neato.MAX_LINEAR_MPS, low_open=True),
        Param('angular_radps', 1.0, 'turn rate at start, rad/s', low=0.0,
              high=neato.MAX_ANGULAR_RADPS, low_open=True),
        Param('key_timeout_s', 0.0, 'stop after this long with no key; 0 = never', low=0.0),
    )

    def __init__(self, stream=None, **kwargs):
        Controller.__init__(self, **kwargs)
        self.keys = TeleopKeys(self.params.linear_mps, self.params.angular_radps,
                               self.params.max_linear_mps, self.params.max_angular_radps)
        self.stream = stream if stream is not None else sys.stdin
        self.last_key_s = None

    def read_key(self):
        """One key if one is waiting, else None (never blocks long). A key that is no key
        (the rest of an arrow's or Alt+key's escape sequence) is ''; a terminal that closed
        reads as a quit key."""
        try:
            ready, _, _ = select.select([self.stream], [], [], 0.0)
            if not ready:
                return None
            data = os.read(self.stream.fileno(), 1)
            if data == ESC and self._escape_sequence():
                return ''
        except (OSError, ValueError):   # the terminal is gone (or its descriptor closed)
            data = b''
        if not data:
            return QUIT_KEYS[0]
        return data.decode('utf-8', 'replace')

    def _next_byte(self):
        """The next byte if one comes within ESCAPE_WAIT_S, else b''."""
        more, _, _ = select.select([self.stream], [], [], ESCAPE_WAIT_S)
        return os.read(self.stream.fileno(), 1) if more else b''

    def _escape_sequence(self):
        """After an Esc: read the rest of an escape sequence (an arrow's ESC [ A, a function
        key's ESC O P, an Alt+key's ESC x) and nothing after it; False for a lone Esc."""
        first = self._next_byte()
        if not first:
            return False
        if first in (b'[', b'O'):       # CSI / SS3: parameters, then one final byte @..~
            for _ in range(ESCAPE_MAX_BYTES):
                byte = self._next_byte()
                if not byte or (first == b'O' or 0x40 <= byte[0] <= 0x7e):
                    break
        return True

    def step(self, now_s):
        key = self.read_key()
        while key is not None:
            if self.keys.apply(key):
                self.last_key_s = now_s
                self.say(self.keys.status())
            if self.keys.quit:
                return DONE
            key = self.read_key()
        timeout = self.params.key_timeout_s
        if timeout > 0 and self.last_key_s is not None and now_s - self.last_key_s > timeout:
            self.keys.stop()
        return self.keys.command()

    def say(self, line):
        sys.stdout.write('\r' + line + '\x1b[K\r\n')   # raw mode: return the carriage by hand
        sys.stdout.flush()

    def run(self, preempt=None):
        if not self.stream.isatty():
            rospy.logfatal('teleop: standard input is not a terminal; run it in a terminal '
                           '(roslaunch warmup_project teleop.launch opens one)')
            self.stop()
            return ABORTED
        saved = termios.tcgetattr(self.stream)
        try:
            tty.setraw(self.stream.fileno())
            for line in HELP.splitlines():
                self.say(line)
            return Controller.run(self, preempt)
        finally:
            termios.tcsetattr(self.stream, termios.TCSADRAIN, saved)
            self.stop()


def main():
    outcome = run_node(Teleop, 'teleop')
    sys.exit(1 if outcome == ABORTED else 0)
