"""Declared, validated parameters: one table per node, read once at start.

Pure: `read_params` takes a getter (rospy.get_param in a node, a dict's get in a
test), so every range check is unit-tested without a master.

    PARAMS = (Param('side_m', 1.0, 'length of each side', low=0.2, high=10.0), ...)
    p = read_params(PARAMS, rospy.get_param, prefix='~')
    p.side_m
"""
import math


class ParamError(ValueError):
    """A parameter with a wrong type or out of its valid range."""


class Param(object):
    """One tunable: name, default, a one-line doc, and its valid range or choices.

    low/high are inclusive bounds unless low_open/high_open; choices lists the
    values a string may take.
    """

    def __init__(self, name, default, doc, low=None, high=None, choices=None,
                 low_open=False, high_open=False):
        self.name, self.default, self.doc = name, default, doc
        self.low, self.high, self.choices = low, high, choices
        self.low_open, self.high_open = low_open, high_open

    def valid_range(self):
        if self.choices is not None:
            return 'one of %s' % ', '.join(repr(c) for c in self.choices)
        lo = '(' if self.low_open else '['
        hi = ')' if self.high_open else ']'
        return '%s%s, %s%s' % (lo, '-inf' if self.low is None else self.low,
                               'inf' if self.high is None else self.high, hi)

    def convert(self, value, prefix=''):
        full = prefix + self.name
        if isinstance(self.default, bool):
            if isinstance(value, bool):
                return value
            if isinstance(value, str) and value.lower() in ('true', 'false'):
                return value.lower() == 'true'
            raise ParamError('%s = %r: must be true or false' % (full, value))
        if isinstance(self.default, (int, float)):
            if isinstance(value, bool):     # float(True) is 1.0: `_rate_hz:=true` is a slip
                raise ParamError('%s = %r: must be a number in %s, not true or false'
                                 % (full, value, self.valid_range()))
            if not isinstance(value, (int, float)):
                try:
                    value = float(value)
                except (TypeError, ValueError):
                    raise ParamError('%s = %r: must be a number in %s'
                                     % (full, value, self.valid_range()))
            value = type(self.default)(value) if isinstance(self.default, float) else value
            if not math.isfinite(value):
                raise ParamError('%s = %r: must be a finite number in %s'
                                 % (full, value, self.valid_range()))
            too_low = self.low is not None and (value < self.low or
                                                (self.low_open and value == self.low))
            too_high = self.high is not None and (value > self.high or
                                                  (self.high_open and value == self.high))
            if too_low or too_high:
                raise ParamError('%s = %r is out of range: valid range %s'
                                 % (full, value, self.valid_range()))
            if isinstance(self.default, int) and float(value) != int(value):
                raise ParamError('%s = %r: must be a whole number in %s'
                                 % (full, value, self.valid_range()))
            return type(self.default)(value)
        value = str(value)
        if self.choices is not None and value not in self.choices:
            raise ParamError('%s = %r: must be %s' % (full, value, self.valid_range()))
        return value


class Params(object):
    """The values read, as attributes; `as_dict()` for logging."""

    def __init__(self, values):
        self.__dict__.update(values)

    def as_dict(self):
        return dict(self.__dict__)

    def __repr__(self):
        return 'Params(%s)' % ', '.join('%s=%r' % kv for kv in sorted(self.__dict__.items()))


def read_params(table, getter, prefix='~', overrides=None):
    """Read every Param of table through getter(name, default); raise ParamError on the first bad one.

    overrides: a dict of values that win over the getter (used by the state machine
    and by tests).
    """
    values = {}
    overrides = overrides or {}
    for p in table:
        raw = overrides[p.name] if p.name in overrides else getter(prefix + p.name, p.default)
        values[p.name] = p.convert(raw, prefix)
    return Params(values)
