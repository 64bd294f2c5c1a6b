"""doc/results.md: the measured figures, each section written by the tool that measures it.

A section lies between `<!-- BEGIN name -->` and `<!-- END name -->`; write_section replaces
that section's body (or adds the section: after the section `after` when the document has
it, else at the end) and leaves every other one as it was, so `make bench`, `make eval` and
`make eval-fresh` each keep their own part current and nobody copies a figure by hand.
"""
import fcntl
import os
import re
import time

HEADER = ('# Measured results\n\nEvery figure below is written by the tool that measured it '
          '(`make bench`, `make eval`, `make eval-fresh`); do not edit by hand.\n')


class ResultsDocError(ValueError):
    """The document's section markers are broken: it is left as it is, for a person to mend."""


def replace_section(text, name, body, after=None):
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
    after_end = '<!-- END %s -->' % after
    if after is not None and text.count(after_end) == 1:
        at = text.index(after_end) + len(after_end)
        return text[:at] + '\n\n' + block + text[at:]
    return text.rstrip('\n') + '\n\n' + block + '\n'


def write_section(path, name, body, after=None):
    """Write one section of the results document at path (created if missing). Two tools
    writing at once take turns (a lock file beside it), and the document is replaced whole
    (written beside, renamed): a reader never meets it half-written. A new section goes
    after the section named after, when there is one."""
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
        text = replace_section(text, name, stamp + body, after)
        tmp = '%s.%d.tmp' % (path, os.getpid())
        with open(tmp, 'w') as f:
            f.write(text)
        os.replace(tmp, path)
