"""doc/results.md: the measured figures, each section written by the tool that measures it.

A section lies between `<!-- BEGIN name -->` and `<!-- END name -->`; write_section replaces
that section's body (or appends the section) and leaves every other one as it was, so
`make bench` and `make eval` each keep their own part current and nobody copies a figure
by hand.
"""
import fcntl
import os
import re
import time

HEADER = ('# Measured results\n\nEvery figure below is written by the tool that measured it '
          '(`make bench`, `make eval`); do not edit by hand.\n')


class ResultsDocError(ValueError):
    """The document's section markers are broken: it is left as it is, for a person to mend."""


def replace_section(text, name, body):
    begin, end = '<!-- BEGIN %s -->' % name, '<!-- END %s -->' % name
    if text.count(begin) != text.count(end) or text.count(begin) > 1:
        # a lost END would make the next write swallow every section up to a later one
        raise ResultsDocError('section %r has %d BEGIN and %d END markers (want one of each, '
                              'or none): mend the document by hand'
                              % (name, text.count(begin), text.count(end)))
    block = '%s\n%s\n%s' % (begin, body.strip('\n'), end)
    pattern = re.compile(re.escape(begin) + '.*?' + re.escape(end), re.S)
    if pattern.search(text):
        return pattern.sub(lambda _m: block, text, count=1)
    return text.rstrip('\n') + '\n\n' + block + '\n'


def write_section(path, name, body):
    """Write one section of the results document at path (created if missing). Two tools
    writing at once take turns (a lock file beside it), and the document is replaced whole
    (written beside, renamed): a reader never meets it half-written."""
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)
    stamp = '_%s, on %s (%d cores)._\n\n' % (time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime()),
                                              os.uname().nodename, os.cpu_count() or 0)
    with open(path + '.lock', 'w') as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        text = HEADER
        if os.path.exists(path):
            with open(path) as f:
                text = f.read()
        text = replace_section(text, name, stamp + body)
        tmp = '%s.%d.tmp' % (path, os.getpid())
        with open(tmp, 'w') as f:
            f.write(text)
        os.replace(tmp, path)
