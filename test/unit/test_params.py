"""params.py: every bad value is refused with its name and valid range."""
import pytest

from warmup_project.params import Param, ParamError, read_params

TABLE = (Param('side_m', 1.0, 'side', low=0.2, high=10.0),
         Param('sides', 4, 'count', low=1, high=100),
         Param('turn', 'left', 'direction', choices=('left', 'right')),
         Param('noise', True, 'noise'),
         Param('speed', 0.2, 'speed', low=0.0, low_open=True))


def test_defaults():
    p = read_params(TABLE, lambda name, default: default)
    assert (p.side_m, p.sides, p.turn, p.noise) == (1.0, 4, 'left', True)


@pytest.mark.parametrize('name, value, words', [
    ('side_m', -1.0, ['~side_m', '[0.2, 10.0]']),
    ('side_m', 'abc', ['~side_m', 'number']),
    ('side_m', float('nan'), ['~side_m', 'finite']),
    ('sides', 2.5, ['~sides', 'whole']),
    ('turn', 'up', ['~turn', "'left'"]),
    ('noise', 3, ['~noise', 'true or false']),
    ('speed', 0.0, ['~speed', '(0.0, inf]']),
    ('side_m', True, ['~side_m', 'not true or false']),     # float(True) would be 1.0
    ('sides', False, ['~sides', 'not true or false']),
])
def test_refusals_name_the_param_and_range(name, value, words):
    with pytest.raises(ParamError) as err:
        read_params(TABLE, lambda n, d: value if n == '~' + name else d)
    for w in words:
        assert w in str(err.value)


def test_overrides_win():
    p = read_params(TABLE, lambda n, d: d, prefix='~square/', overrides={'side_m': 2.0})
    assert p.side_m == 2.0
