"""neato_sim's Param table (sim/node_params.py): the defaults, every kind of refusal, and
the node's docstring listing the same parameters."""
import math
import re

import pytest

from warmup_project.params import ParamError
from warmup_project.sim import node_params

# What the node ran with before its parameters were a Param table
DEFAULTS = dict(world='room', speed=1.0, seed=0, noise=True, profile='neato', no_return=None,
                cmd_timeout_s=0.0, tick_s=0.01, clock_every=1, dropouts=None,
                odom_start=(0.0, 0.0, 0.0), stale_repeat=0.0, link_delay_s=0.0, link_loss=0.0,
                pace_lag_s=0.0, pace_wait_s=0.5, faults=[], scan_latency_s=0.0,
                sensor_period_s=0.05)


def read(**values):
    given = {'~' + k: v for k, v in values.items()}
    return node_params.sim_params(lambda name, default: given.get(name, default))


def test_the_defaults_are_the_nodes():
    assert read() == DEFAULTS


def test_good_values_are_read_as_before():
    p = read(seed='3', noise='false', no_return='inf', dropouts='surface', tick_s=0.005,
             clock_every=5, odom_start='1, 2, 0.5', speed=0.0,
             faults=[{'at_s': 1.0, 'fault': 'laser_blind'}])
    assert (p['seed'], p['noise'], p['no_return'], p['dropouts']) == (3, False, 'inf', 'surface')
    assert p['tick_s'] == 0.005 and p['clock_every'] == 5 and p['speed'] == 0.0
    assert p['odom_start'] == (1.0, 2.0, 0.5)
    assert [(f.name, f.start_s) for f in p['faults']] == [('laser_blind', 1.0)]


@pytest.mark.parametrize('name, value, text', [
    ('world', '', 'a world name or a YAML path'),
    ('scan_latency_s', -0.1, '[0.0, 1.0]'),
    ('speed', math.nan, 'finite'),
    ('speed', 2000.0, '1000.0]'),
    ('seed', -1, '[0, inf]'),
    ('seed', 1.5, 'whole number'),
    ('seed', True, 'whole number'),
    ('noise', 'maybe', 'true or false'),
    ('profile', 'turtlebot', "'gazebo', 'neato'"),
    ('no_return', 'nan', "'zero', 'inf', ''"),
    ('cmd_timeout_s', -1.0, '[0.0, inf]'),
    ('tick_s', 1.0, '(0, 0.05]'),
    ('tick_s', 0.0, '(0, 0.05]'),
    ('clock_every', 0, '[1, inf]'),
    ('clock_every', 3, 'must divide the 5 ticks'),
    ('dropouts', 'often', "'surface', 'per_scan', 'none', ''"),
    ('odom_start', [1.0, 2.0], 'a list [x, y, yaw] of finite numbers'),
    ('odom_start', [1.0, 2.0, math.inf], 'is not usable'),
    ('stale_repeat', 1.5, '[0.0, 1.0]'),
    ('link_delay_s', 6.0, '[0.0, 5.0]'),
    ('link_loss', 1.0, '[0.0, 0.75]'),
    ('link_loss', 0.9, '[0.0, 0.75]'),     # bursts of 3 lose at most 3 of every 4
    ('pace_lag_s', -0.1, '[0.0, inf]'),
    ('pace_wait_s', 0.0, '(0.0, 10.0]'),
    ('faults', [{'at_s': 1.0, 'fault': 'no_such_fault'}], 'fault in '),
    ('faults', 'laser_blind', 'must be a list'),
])
def test_a_bad_value_is_refused_naming_the_param_and_what_it_may_be(name, value, text):
    with pytest.raises(ParamError) as err:
        read(**{name: value})
    assert '~' + name in str(err.value) and text in str(err.value)


def test_the_node_docstring_lists_the_table():
    from warmup_project.sim import node
    listed = re.findall(r'^  ~(\w+) ', node.__doc__, re.M)
    assert listed == [p.name for p in node_params.PARAMS]
