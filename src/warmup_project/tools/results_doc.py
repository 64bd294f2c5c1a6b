"""doc/results.md: the measured figures, each section written by the tool that measures it.

A section lies between `<!-- BEGIN name -->` and `<!-- END name -->`; write_section replaces
that section's body (or appends the section) and leaves every other one as it was, so
`make bench` and `make eval` each keep their own part current and nobody copies a figure
by hand.
"""
import os
import re
import time

HEADER = ('# Measured results\n\nEvery figure below is written by the tool that measured it '
          '(`make bench`, `make eval`); do not edit by hand.\n')


def replace_section(text, name, body):
    begin, end = '<!-- BEGIN %s -->' % name, '<!-- END %s -->' % name
    block = '%s\n%s\n%s' % (begin, body.strip('\n'), end)
    pattern = re.compile(re.escape(begin) + '.*?' + re.escape(end), re.S)
    if pattern.search(text):
        return pattern.sub(lambda _m: block, text, count=1)
    return text.rstrip('\n') + '\n\n' + block + '\n'


def write_section(path, name, body):
    """Write one section of the results document at path (created if missing)."""
    text = HEADER
    if os.path.exists(path):
        with open(path) as f:
            text = f.read()
    stamp = '_%s, on %s (%d cores)._\n\n' % (time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime()),
                                              os.uname().nodename, os.cpu_count() or 0)
    text = replace_section(text, name, stamp + body)
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)
