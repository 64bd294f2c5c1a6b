"""The launch files and the Param tables agree: a param a launch file sets exists in the
node's table, and the launch arg feeding it has the table's default and its text (one source
of truth: the table; a launch file that needs another value says so in ALLOWED_DIFFERENCES;
`python3 -m warmup_project.tools.launch_docs --write` rewrites docs that drifted)."""
import glob
import os
import xml.etree.ElementTree as ET

import pytest

from warmup_project.params import ParamError
from warmup_project.tools import launch_docs

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLES = launch_docs.node_tables()
# (launch file, param) -> why its launch default differs from the node's own
ALLOWED_DIFFERENCES = {
    ('obstacle_avoid.launch', 'goal_x'): "the obstacles world's goal, 3.5 m ahead",
    ('obstacle_avoid.launch', 'goal_y'): "the scorer's goal is unset ('') unless given",
    ('fsm.launch', 'follow/window_bearing_rad'): 'after a square the person may be anywhere',
    ('fsm.launch', 'follow/window_range_m'): 'after a square the person may be anywhere',
}
LAUNCHES = sorted(glob.glob(os.path.join(ROOT, 'launch', '*.launch')))


def same(a, b):
    try:
        return abs(float(a) - float(b)) <= 1e-4 * max(1.0, abs(float(b)))   # 0.7854 is pi/4
    except (TypeError, ValueError):
        return str(a).lower() == str(b).lower()


def node_params(path):
    """(node type, its Param table, param name, value, arg) for each <param> of a
    warmup_project node in the launch file; a value `$(arg X)` is read as X's default (None
    when X has none), and arg is X (None for a literal value)."""
    root = ET.parse(path).getroot()
    args = {a.get('name'): a.get('default') for a in root.iter('arg')}
    for node in root.iter('node'):
        params = TABLES.get(node.get('type'))
        if node.get('pkg') != 'warmup_project' or params is None:
            continue
        for param in node.iter('param'):
            name, value, arg = param.get('name'), param.get('value') or '', None
            if value.startswith('$(arg ') and value.endswith(')'):
                arg = value[len('$(arg '):-1].strip()
                value = args.get(arg)
            yield node.get('type'), params, name, value, arg


@pytest.mark.parametrize('path', LAUNCHES, ids=os.path.basename)
def test_launch_params_exist_and_take_the_tables_defaults(path):
    problems = []
    for node_type, params, name, default, arg in node_params(path):
        if name not in params:
            problems.append('%s sets ~%s, which %s does not have' % (
                os.path.basename(path), name, node_type))
            continue
        key = (os.path.basename(path), name)
        if arg is not None and default is not None and key not in ALLOWED_DIFFERENCES and \
                not same(default, params[name].default):
            problems.append('%s: arg %s defaults to %r, ~%s to %r' % (
                key[0], arg, default, name, params[name].default))
    assert problems == []


@pytest.mark.parametrize('path', LAUNCHES, ids=os.path.basename)
def test_launch_defaults_are_values_the_node_takes(path):
    # a default rounded past its param's bound (1.5708 for a high of pi/2) made the node
    # refuse its own launch file; only the rostests saw it
    problems = []
    for _, params, name, value, _ in node_params(path):
        if name not in params or value is None or '$(' in value:
            continue
        try:
            params[name].convert(value, prefix='~')
        except ParamError as e:
            problems.append('%s: %s' % (os.path.basename(path), e))
    assert problems == []


@pytest.mark.parametrize('path', LAUNCHES, ids=os.path.basename)
def test_launch_arg_docs_say_what_the_tables_say(path):
    assert launch_docs.disagreements(path, TABLES) == []


def test_a_drifted_doc_is_caught_and_rewritten(tmp_path):
    launch = tmp_path / 'x.launch'
    launch.write_text('<launch>\n  <arg name="side_m" default="1.0" doc="how big"/>\n'
                      '  <node pkg="warmup_project" type="drive_square" name="d">\n'
                      '    <param name="side_m" value="$(arg side_m)"/>\n  </node>\n</launch>\n')
    fixes = launch_docs.disagreements(str(launch), TABLES)
    assert [f[0] for f in fixes] == ['side_m']
    launch_docs.rewrite(str(launch), fixes)
    assert launch_docs.disagreements(str(launch), TABLES) == []
    assert 'doc="%s"' % TABLES['drive_square']['side_m'].doc in launch.read_text()


BEHAVIOURS = ('drive_square', 'wall_follow', 'person_follow', 'obstacle_avoid', 'fsm')


def behaviour_remaps(tmp_path, monkeypatch, launch, inner_args='', outer_remaps=()):
    """The remappings roslaunch gives the behaviour node of launch/LAUNCH.launch when it is
    included in a group with outer_remaps [(from, to)] around it: {from: to}, the last
    remap of a name winning as in rospy's own reading of its arguments."""
    roslaunch = pytest.importorskip('roslaunch.xmlloader')
    import roslaunch.config
    monkeypatch.setenv('ROS_PACKAGE_PATH', os.pathsep.join(
        p for p in (ROOT, os.environ.get('ROS_PACKAGE_PATH', '')) if p))
    outer = tmp_path / 'outer.launch'
    outer.write_text('<launch>\n  <group ns="g">\n%s    <include file="%s">\n%s    </include>\n'
                     '  </group>\n</launch>\n' % (
                         ''.join('    <remap from="%s" to="%s"/>\n' % r for r in outer_remaps),
                         os.path.join(ROOT, 'launch', launch + '.launch'), inner_args))
    config = roslaunch.config.ROSLaunchConfig()
    roslaunch.xmlloader.XmlLoader().load(str(outer), config, verbose=False)
    node = next(n for n in config.nodes if n.type == launch)
    remaps = dict((a, b) for a, b in node.remap_args)
    remaps['<nodes>'] = sorted(n.type for n in config.nodes)
    return remaps


@pytest.mark.parametrize('launch', BEHAVIOURS)
def test_a_remap_around_a_launch_file_reaches_its_node(tmp_path, monkeypatch, launch):
    # as the replay tests and any multi-robot launch do: <group><remap scan to /scan/>...
    remaps = behaviour_remaps(tmp_path, monkeypatch, launch,
                              outer_remaps=[('scan', '/scan'), ('odom', '/odom')])
    assert remaps.get('scan') == '/scan'
    assert remaps.get('odom', 'odom') == '/odom'


@pytest.mark.parametrize('launch', BEHAVIOURS)
def test_the_scan_arg_picks_the_topic_the_node_reads(tmp_path, monkeypatch, launch):
    remaps = behaviour_remaps(tmp_path, monkeypatch, launch,
                              inner_args='      <arg name="scan" value="stable_scan"/>\n')
    assert remaps.get('scan') == 'stable_scan'
    assert 'scan' not in behaviour_remaps(tmp_path, monkeypatch, launch)


@pytest.mark.parametrize('launch', BEHAVIOURS + ('teleop',))
def test_with_the_guard_on_the_robot_the_controller_still_goes_through_it(
        tmp_path, monkeypatch, launch):
    # README: on a poor link cmd_guard runs on the robot (guard.launch there); the laptop's
    # launch file must then start no second cmd_guard (same name: the master would kill the
    # robot's) and still publish to the guard's cmd_vel_in, not to the driver's cmd_vel
    here = behaviour_remaps(tmp_path, monkeypatch, launch)
    assert 'cmd_guard' in here['<nodes>'] and here.get('cmd_vel') == 'cmd_vel_in'
    remote = behaviour_remaps(tmp_path, monkeypatch, launch,
                              inner_args='      <arg name="guard_on_robot" value="true"/>\n'
                                         '      <arg name="sim" value="false"/>\n')
    assert 'cmd_guard' not in remote['<nodes>'] and remote.get('cmd_vel') == 'cmd_vel_in'
    # in the simulator the "robot" is here: the guard starts here, or nothing would move it
    simulated = behaviour_remaps(tmp_path, monkeypatch, launch,
                                 inner_args='      <arg name="guard_on_robot" value="true"/>\n'
                                            '      <arg name="sim" value="true"/>\n')
    assert 'cmd_guard' in simulated['<nodes>'] and simulated.get('cmd_vel') == 'cmd_vel_in'
    bare = behaviour_remaps(tmp_path, monkeypatch, launch,
                            inner_args='      <arg name="guard" value="false"/>\n')
    assert 'cmd_guard' not in bare['<nodes>'] and bare.get('cmd_vel', 'cmd_vel') == 'cmd_vel'
