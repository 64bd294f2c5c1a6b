"""launch_docs: the launch files' arg docs, written from the Param tables (one source).

A launch file's <arg> that feeds a node's ~param (<param name="p" value="$(arg a)"/>) says
what the param says: its doc= is the Param's text, with launch-specific words after it if
any (the table's text must come first). An arg that feeds several params (the controller's
and the scorer's follow_m) says what the first of them says. This module finds every such arg, says which docs
disagree, and can rewrite them:

    python3 -m warmup_project.tools.launch_docs           list the disagreements (exit 1)
    python3 -m warmup_project.tools.launch_docs --write   set each to its Param's text

test/unit/test_launch_params.py fails while any disagree. An arg in LAUNCH_OWN_DOCS means
something of its own in that launch file (it feeds a param with another meaning there) and
keeps its doc, and so does an arg in OWN_ARGS in every file.
"""
import argparse
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

from warmup_project import fsm, guard_node, score_node
from warmup_project.controllers.base import COMMON_PARAMS
from warmup_project.controllers.drive_square import DriveSquare
from warmup_project.controllers.obstacle_avoid import ObstacleAvoid
from warmup_project.controllers.person_follow import PersonFollow
from warmup_project.controllers.teleop import Teleop
from warmup_project.controllers.wall_follow import WallFollow
from warmup_project.sim import node_params

LAUNCH_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))), 'launch')
# (launch file, arg) -> why its doc is its own
LAUNCH_OWN_DOCS = {
    ('fsm.launch', 'search_bearing_rad'): 'the follower\'s window, as the search after a square',
    ('fsm.launch', 'search_range_m'): 'the follower\'s window, as the search after a square',
}
# arg -> why it is its own everywhere
OWN_ARGS = {'world': "the simulator's world (the scorer is only told where its walls are)"}
ARG_VALUE = re.compile(r'^\$\(arg\s+([A-Za-z0-9_/]+)\s*\)$')


def _table(params, prefix=''):
    return {prefix + p.name: p for p in params}


def node_tables():
    """node type -> {param name: Param} for every node of the package with a table."""
    follow = _table(COMMON_PARAMS + PersonFollow.PARAMS, 'follow/')
    square = _table(COMMON_PARAMS + DriveSquare.PARAMS, 'square/')
    return {
        'drive_square': _table(COMMON_PARAMS + DriveSquare.PARAMS),
        'wall_follow': _table(COMMON_PARAMS + WallFollow.PARAMS),
        'person_follow': _table(COMMON_PARAMS + PersonFollow.PARAMS),
        'obstacle_avoid': _table(COMMON_PARAMS + ObstacleAvoid.PARAMS),
        'teleop': _table(COMMON_PARAMS + Teleop.PARAMS),
        'cmd_guard': _table(guard_node.PARAMS),
        'score': _table(score_node.PARAMS),
        'fsm': dict(_table(fsm.PARAMS), **follow, **square),
        'neato_sim': _table(node_params.PARAMS),
    }


def fed_args(path, tables):
    """[(arg name, Param)] for the args of a launch file that feed a table's param, each arg
    once, with the first param it feeds."""
    out, seen = [], set()
    for node in ET.parse(path).getroot().iter('node'):
        params = tables.get(node.get('type'))
        if node.get('pkg') != 'warmup_project' or params is None:
            continue
        for param in node.iter('param'):
            match = ARG_VALUE.match(param.get('value') or '')
            if match and param.get('name') in params and match.group(1) not in seen:
                seen.add(match.group(1))
                out.append((match.group(1), params[param.get('name')]))
    return out


def disagreements(path, tables=None):
    """[(arg, its doc, the Param's doc)] where the arg's doc does not begin with the table's."""
    tables = tables if tables is not None else node_tables()
    name = os.path.basename(path)
    docs = {a.get('name'): a.get('doc') or '' for a in ET.parse(path).getroot().iter('arg')}
    out = []
    for arg, param in fed_args(path, tables):
        if (name, arg) in LAUNCH_OWN_DOCS or arg in OWN_ARGS or arg not in docs:
            continue
        if not docs[arg].startswith(param.doc):
            out.append((arg, docs[arg], param.doc))
    return out


def _xml_attr(text):
    return text.replace('&', '&amp;').replace('"', '&quot;').replace('<', '&lt;')


def rewrite(path, fixes):
    """Set each arg's doc= to the given text in the file, keeping the rest of it as it is."""
    with open(path) as f:
        text = f.read()
    for arg, _old, new in fixes:
        doc = _xml_attr(new)
        pattern = re.compile(r'(<arg\s+name="%s"[^>]*?\sdoc=")([^"]*)(")' % re.escape(arg))
        text, n = pattern.subn(lambda m: m.group(1) + doc + m.group(3), text, 1)
        if n == 0:          # no doc= yet: add one before the tag's end
            pattern = re.compile(r'(<arg\s+name="%s"[^>]*?)(\s*/>)' % re.escape(arg))
            text, n = pattern.subn(lambda m: m.group(1) + ' doc="' + doc + '"' + m.group(2),
                                   text, 1)
        if n != 1:
            raise ValueError('%s: no arg %s to rewrite' % (path, arg))
    with open(path, 'w') as f:
        f.write(text)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--write', action='store_true', help='rewrite the docs that disagree')
    parser.add_argument('--launch-dir', default=LAUNCH_DIR)
    args = parser.parse_args(argv)
    tables = node_tables()
    found = 0
    for path in sorted(glob.glob(os.path.join(args.launch_dir, '*.launch'))):
        fixes = disagreements(path, tables)
        found += len(fixes)
        for arg, old, new in fixes:
            print('%s: arg %s: %r, the table says %r' % (os.path.basename(path), arg, old, new))
        if args.write and fixes:
            rewrite(path, fixes)
    if found and not args.write:
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
