"""Shared by the unit tests: warmup_project importable from src/ without a catkin build,
the real recordings of ../shared/bags (override with WARMUP_BAGS), and Hypothesis with no
deadline."""
import os
import sys

import pytest
from hypothesis import settings

# Property tests assert what the code computes, never how fast: Hypothesis's default 200 ms
# deadline per example failed test_yaw_is_tfs on its first example (the lazy import of
# tf.transformations took 320 ms while the machine was busy), a timed test that flakes.
settings.register_profile('warmup_project', deadline=None)
settings.load_profile('warmup_project')

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(ROOT, 'src')
if SRC not in sys.path:
    sys.path.insert(0, SRC)


def bags_dir():
    """Where the real Neato recordings are: $WARMUP_BAGS, else <repo>/../shared/bags."""
    return os.environ.get('WARMUP_BAGS') or os.path.join(ROOT, '..', 'shared', 'bags')


@pytest.fixture
def bag_path():
    """bag_path('wall_follow_right_2017') -> the recording's path, or the test is skipped."""
    def find(name):
        path = os.path.join(bags_dir(), name if name.endswith('.bag') else name + '.bag')
        if not os.path.isfile(path):
            pytest.skip('recording %s not found (set WARMUP_BAGS)' % path)
        return path
    return find
