#!/usr/bin/python3
"""One bad parameter per node: exit status non-zero, the message names the parameter and its
valid range (param_refusal.test). Each node runs with a unique __name so that its private
parameter (set on the command line, `_name:=value`) belongs to it alone."""
import re
import subprocess
import unittest

import rostest

RUN_WALL_S = 30.0
# node script -> (bad private param, value, text of the valid range the message must hold)
CASES = {
    'neato_sim': ('tick_s', '1.0', '(0, 0.05]'),
    'neato_sim_world': ('world', 'no_such_world', 'worlds shipped: '),
    'drive_square': ('side_m', '-1', '[0.05, 20.0]'),
    'wall_follow': ('distance_m', '0.1', '[0.25, 2.0]'),
    'person_follow': ('follow_m', '0.1', '[0.3, 3.0]'),
    'obstacle_avoid': ('cruise_mps', '0', '(0.0, 0.3]'),
    'fsm': ('follow/follow_m', '0.1', '[0.3, 3.0]'),
    'cmd_guard': ('timeout_s', '0', '[0.05, 10.0]'),
    'teleop': ('linear_mps', '-1', '(0.0, 0.3]'),
    'score': ('side_m', '-1', '(0.0, inf]'),
}


def run(script, param, value):
    name = 'bad_' + re.sub(r'\W', '_', script)
    cmd = ['rosrun', 'warmup_project', script.split('_world')[0], '__name:=' + name,
           '_%s:=%s' % (param, value)]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          stdin=subprocess.DEVNULL, timeout=RUN_WALL_S)
    return proc.returncode, proc.stdout.decode('utf-8', 'replace')


class ParamRefusal(unittest.TestCase):
    def check(self, script):
        param, value, valid = CASES[script]
        rc, out = run(script, param, value)
        self.assertNotEqual(rc, 0, '%s accepted %s=%s:\n%s' % (script, param, value, out))
        self.assertIn('~' + param, out, out)
        self.assertIn(valid, out, '%s: the message does not give the valid range %r:\n%s'
                      % (script, valid, out))


def _case(script):
    def test(self):
        self.check(script)
    return test


for _script in CASES:
    setattr(ParamRefusal, 'test_' + _script, _case(_script))


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'param_refusal', ParamRefusal)
