"""Worlds: the YAML format, its loading and validation, shared by the simulator, the scorer
and the tools.

A world is plain data: wall segments, round obstacles, the robot's start pose
and, optionally, a walking person and furniture. This module finds a world by name
(worlds_dir()) or path, reads it from YAML and refuses a bad file with a message that
names the file and the key; what it builds is a world_geometry.World, which answers the
geometric questions (ray casts, the nearest wall or obstacle).

The YAML format (every length in metres, every angle in radians):

    robot: {x: 0.0, y: 0.0, yaw: 0.0}           # start pose in the world frame
    walls: [[[x, y], [x, y], ...], ...]         # polylines (optional)
    obstacles: [{x: 1.0, y: 0.5, r: 0.15}, ...] # circles (optional)
    person:                                     # optional: a walking pair of legs
      path: [[x, y], [x, y, pause_s], ...]      # waypoints walked in order from the first;
                                                # an optional third value waits there, s
      speed: 0.25                               # m/s
      loop: true                                # back to the first waypoint (default true)
      leg_radius: 0.06                          # default 0.06
      leg_separation: 0.25                      # centre to centre, default 0.25
      taps: [2]                                 # optional: arriving at these waypoints the
      tap_reach: 1.0                            # person taps the bumper if the robot's centre
                                                # is this near (default 1.0 m): the demo's story
      bumps_into_robot: false                   # default false: they walk round the robot;
                                                # true: on until a leg touches it, and wait
                                                # there (a person who bumps into the robot)
    others:                                     # optional: other people, walking as the
      - {path: [[x, y], ...], speed: 0.3}       #   person does (the same keys but taps,
                                                #   tap_reach and bumps_into_robot): the laser
                                                #   sees them and the robot bumps into
                                                #   them, but they are not
                                                #   the one to follow (a distractor); the
                                                #   simulator stops them short of the robot
                                                #   and of the person (who walks round
                                                #   them), not of each other
    furniture:                                  # optional: tables and chairs, as their legs
      - {type: table, x: 1.0, y: 0.5, yaw: 0.3} # a group of four round legs at the corners
      - {type: chair, x: -1.0, y: 1.2}          #   of a width x depth rectangle about (x, y),
      - {type: table, x: 0, y: 2, width: 1.6,   #   turned by yaw (default 0); width, depth
         depth: 0.9, leg_radius: 0.04}          #   and leg_radius default to the type's

Furniture types (FURNITURE_TYPES): table 1.2 x 0.8 m with legs of radius 0.03 m,
chair 0.45 x 0.45 m with legs of radius 0.015 m. The legs are round obstacles (they
are appended to `obstacles`, so the laser sees them and the robot bumps into
them); `furniture` keeps which obstacles belong to which piece.

No rospy here.
"""
import math
import os
from collections import namedtuple

import numpy as np
import yaml

from warmup_project.geometry import Pose2D, to_parent
from warmup_project.neato import ROBOT_RADIUS_M
from warmup_project.world_geometry import World

# The source tree's worlds/ folder, found from this file (src/warmup_project/world.py):
# where the worlds are when no catkin workspace is sourced (the unit tests, a bare checkout).
# A sourced devel or install space is asked first: see worlds_dir().
WORLDS_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                           '..', '..', 'worlds'))
PACKAGE_NAME = 'warmup_project'
WORLD_SUFFIX = '.yaml'

TOP_KEYS = ('robot', 'walls', 'obstacles', 'person', 'others', 'furniture')
ROBOT_KEYS = ('x', 'y', 'yaw')
OBSTACLE_KEYS = ('x', 'y', 'r')
PERSON_KEYS = ('path', 'speed', 'loop', 'leg_radius', 'leg_separation', 'taps', 'tap_reach',
               'bumps_into_robot')
PERSON_ONLY_KEYS = ('taps', 'tap_reach', 'bumps_into_robot')
DEFAULT_TAP_REACH_M = 1.0       # the robot's centre this near the person's: a foot reaches it
DEFAULT_LOOP = True
DEFAULT_BUMPS_INTO_ROBOT = False    # the person walks round the robot
DEFAULT_LEG_RADIUS_M = 0.06
DEFAULT_LEG_SEPARATION_M = 0.25
MAX_PERSON_SPEED_MPS = 3.0      # a walking person; anything faster is a typo
FURNITURE_KEYS = ('type', 'x', 'y', 'yaw', 'width', 'depth', 'leg_radius')
FurnitureType = namedtuple('FurnitureType', 'width_m depth_m leg_radius_m')
FURNITURE_TYPES = {
    'table': FurnitureType(1.2, 0.8, 0.03),
    'chair': FurnitureType(0.45, 0.45, 0.015),
}
MAX_FURNITURE_SIZE_M = 5.0      # a table wider than a room is a typo
MAX_COORDINATE_M = 1000.0       # a world bigger than a kilometre is a typo

Furniture = namedtuple('Furniture', 'type x y yaw width_m depth_m leg_radius_m legs')
Furniture.__doc__ = """A piece of furniture: its type, centre and yaw in world, size, and legs
(numpy (4, 3) x, y, r of its legs in world, the same circles as in World.obstacles)."""

PersonConfig = namedtuple('PersonConfig',
                          'path pauses_s speed_mps loop leg_radius_m leg_separation_m taps '
                          'tap_reach_m bumps_into_robot')
PersonConfig.__new__.__defaults__ = ((), DEFAULT_TAP_REACH_M, DEFAULT_BUMPS_INTO_ROBOT)
PersonConfig.__doc__ = """A person's walk: path (K, 2) waypoints in world, pauses_s (K,) wait
at each waypoint, speed_mps, loop, leg_radius_m, leg_separation_m (centre to centre); taps,
the waypoints (indices) where, on arriving, the person taps the robot's bumper with a foot if
the robot's centre is within tap_reach_m (a scripted event for the demo); bumps_into_robot:
walk on until a leg touches the robot instead of round it (sim.person)."""


class WorldError(ValueError):
    """A world file that cannot be used; the message names the file and the key."""


# --- loading -------------------------------------------------------------------------------

_share_cache = {}


def worlds_dir():
    """The package's worlds/ folder: in its share directory as ROS finds it (rospkg, through
    ROS_PACKAGE_PATH: the source folder in a devel space, share/warmup_project in an install
    space), else the source tree's (WORLDS_DIR), for a checkout with no workspace sourced."""
    key = os.environ.get('ROS_PACKAGE_PATH', '')
    if key not in _share_cache:
        share = None
        if key:
            try:
                import rospkg
                share = rospkg.RosPack().get_path(PACKAGE_NAME)
            except Exception:   # rospkg missing, or the package not on ROS_PACKAGE_PATH
                share = None
        _share_cache[key] = share
    share = _share_cache[key]
    if share and os.path.isdir(os.path.join(share, 'worlds')):
        return os.path.join(share, 'worlds')
    return WORLDS_DIR


def resolve_world_path(name_or_path):
    """worlds/NAME.yaml of the package for a bare name, else the path as given."""
    text = str(name_or_path)
    if os.sep in text or text.endswith(WORLD_SUFFIX) or os.path.exists(text):
        return os.path.abspath(os.path.expanduser(text))
    return os.path.join(worlds_dir(), text + WORLD_SUFFIX)


def available_worlds():
    """The names of the worlds shipped in the package's worlds/ folder."""
    folder = worlds_dir()
    if not os.path.isdir(folder):
        return []
    return sorted(f[:-len(WORLD_SUFFIX)] for f in os.listdir(folder)
                  if f.endswith(WORLD_SUFFIX))


def load_world(name_or_path):
    """A World from a bare name (worlds/NAME.yaml) or a path to any YAML file.

    Raises WorldError naming the file and the key for anything wrong.
    """
    path = resolve_world_path(name_or_path)
    if not os.path.isfile(path):
        raise WorldError('%s: no such world file (worlds shipped: %s)'
                         % (path, ', '.join(available_worlds()) or 'none'))
    try:
        with open(path, encoding='utf-8') as stream:
            data = yaml.safe_load(stream)
    except yaml.YAMLError as err:
        raise WorldError('%s: not valid YAML: %s' % (path, err))
    except (OSError, UnicodeDecodeError) as err:
        raise WorldError('%s: cannot be read as a UTF-8 text file: %s' % (path, err))
    name = os.path.splitext(os.path.basename(path))[0]
    return world_from_dict(data, source=path, name=name)


def world_from_dict(data, source='<memory>', name='world'):
    """A World from already-parsed YAML data; see the module docstring for the format."""
    check = _Checker(source)
    if not isinstance(data, dict):
        check.fail('(top level)', 'must be a mapping with keys %s' % ', '.join(TOP_KEYS))
    check.known_keys('(top level)', data, TOP_KEYS)
    if 'robot' not in data:
        check.fail('robot', 'missing (the start pose {x, y, yaw} is required)')
    robot = check.mapping('robot', data['robot'], ROBOT_KEYS, required=ROBOT_KEYS)
    start = Pose2D(check.number('robot.x', robot['x']), check.number('robot.y', robot['y']),
                   check.number('robot.yaw', robot['yaw']))

    segments = []
    walls = data.get('walls', [])
    walls = check.sequence('walls', walls if walls is not None else None)
    for i, line in enumerate(walls):
        key = 'walls[%d]' % i
        points = [check.point('%s[%d]' % (key, k), p) for k, p in enumerate(check.sequence(key, line))]
        if len(points) < 2:
            check.fail(key, 'a wall polyline needs at least 2 points, got %d' % len(points))
        segments += [(a[0], a[1], b[0], b[1]) for a, b in zip(points[:-1], points[1:])]

    obstacles = []
    obs = data.get('obstacles', [])
    for i, item in enumerate(check.sequence('obstacles', obs if obs is not None else None)):
        key = 'obstacles[%d]' % i
        o = check.mapping(key, item, OBSTACLE_KEYS, required=OBSTACLE_KEYS)
        r = check.number(key + '.r', o['r'])
        if r <= 0.0:
            check.fail(key + '.r', 'radius must be > 0, got %r' % r)
        obstacles.append((check.number(key + '.x', o['x']), check.number(key + '.y', o['y']), r))

    person = None
    if 'person' in data:
        person = _person(check, data['person'])
    others = []
    items = data.get('others', [])
    for i, item in enumerate(check.sequence('others', items if items is not None else None)):
        others.append(_person(check, item, 'others[%d]' % i))

    furniture = []
    items = data.get('furniture', [])
    for i, item in enumerate(check.sequence('furniture', items if items is not None else None)):
        furniture.append(_furniture(check, 'furniture[%d]' % i, item))

    world = World(segments, obstacles, start, person, name=name, source=source,
                  furniture=furniture, others=others)
    clearance = world.distance_to_nearest(start.x, start.y)
    if clearance < ROBOT_RADIUS_M:
        check.fail('robot', 'the robot (radius %.3f m) at (%.2f, %.2f) starts inside or touching '
                   'a wall or obstacle (clearance %.3f m)'
                   % (ROBOT_RADIUS_M, start.x, start.y, clearance))
    walkers = [('person', person)] if person is not None else []
    for key, walker in walkers + [('others[%d]' % i, o) for i, o in enumerate(others)]:
        px, py = walker.path[0]
        gap = math.hypot(px - start.x, py - start.y) - ROBOT_RADIUS_M \
            - 0.5 * walker.leg_separation_m - walker.leg_radius_m
        if gap < 0.0:
            check.fail(key + '.path[0]', 'the walker starts on top of the robot')
    return world


def _person(check, value, key_name='person'):
    """A walker's PersonConfig: the person's, or (key_name 'others[i]') another's, who
    taps no bumper."""
    keys = PERSON_KEYS if key_name == 'person' else tuple(k for k in PERSON_KEYS
                                                        if k not in PERSON_ONLY_KEYS)
    p = check.mapping(key_name, value, keys, required=('path', 'speed'))
    path, pauses = [], []
    for k, item in enumerate(check.sequence(key_name + '.path', p['path'])):
        key = '%s.path[%d]' % (key_name, k)
        if isinstance(item, (list, tuple)) and len(item) == 3:
            path.append(check.point(key, item[:2]))
            pause = check.number(key + '[2]', item[2])
            if pause < 0.0:
                check.fail(key + '[2]', 'a pause must be >= 0 s, got %r' % pause)
            pauses.append(pause)
        else:
            path.append(check.point(key, item))
            pauses.append(0.0)
    if not path:
        check.fail(key_name + '.path', 'needs at least one waypoint')
    speed = check.number(key_name + '.speed', p['speed'])
    if not 0.0 <= speed <= MAX_PERSON_SPEED_MPS:
        check.fail(key_name + '.speed', 'must be in [0, %g] m/s, got %r'
                   % (MAX_PERSON_SPEED_MPS, speed))
    loop = check.flag(key_name + '.loop', p.get('loop', DEFAULT_LOOP))
    leg_r = check.number(key_name + '.leg_radius', p.get('leg_radius', DEFAULT_LEG_RADIUS_M))
    leg_sep = check.number(key_name + '.leg_separation',
                           p.get('leg_separation', DEFAULT_LEG_SEPARATION_M))
    if leg_r <= 0.0:
        check.fail(key_name + '.leg_radius', 'must be > 0, got %r' % leg_r)
    if leg_sep < 2.0 * leg_r:
        check.fail(key_name + '.leg_separation', 'must be at least twice leg_radius (%g), got %r'
                   % (2.0 * leg_r, leg_sep))
    taps = []
    for k, index in enumerate(check.sequence(key_name + '.taps', p.get('taps', []))):
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < len(path):
            check.fail(key_name + '.taps[%d]' % k, 'must be a waypoint index in [0, %d], got %r'
                       % (len(path) - 1, index))
        taps.append(index)
    reach = check.number(key_name + '.tap_reach', p.get('tap_reach', DEFAULT_TAP_REACH_M))
    if reach <= 0.0:
        check.fail(key_name + '.tap_reach', 'must be > 0 m, got %r' % reach)
    bumps = check.flag(key_name + '.bumps_into_robot',
                       p.get('bumps_into_robot', DEFAULT_BUMPS_INTO_ROBOT))
    return PersonConfig(np.array(path, dtype=float), np.array(pauses, dtype=float),
                        speed, loop, leg_r, leg_sep, tuple(taps), reach, bumps)


def furniture_legs(x, y, yaw, width_m, depth_m, leg_radius_m):
    """(4, 3) x, y, r of the legs at the corners of a width x depth rectangle about (x, y),
    its width along yaw; each leg's centre is leg_radius_m inside the corner."""
    half_w, half_d = 0.5 * width_m - leg_radius_m, 0.5 * depth_m - leg_radius_m
    corners = [(half_w, half_d), (-half_w, half_d), (-half_w, -half_d), (half_w, -half_d)]
    return np.array([to_parent((x, y, yaw), corner) + (leg_radius_m,) for corner in corners])


def _furniture(check, key, value):
    f = check.mapping(key, value, FURNITURE_KEYS, required=('type', 'x', 'y'))
    kind = f['type']
    if not isinstance(kind, str) or kind not in FURNITURE_TYPES:
        check.fail(key + '.type', 'unknown furniture type %r (known: %s)'
                   % (kind, ', '.join(sorted(FURNITURE_TYPES))))
    default = FURNITURE_TYPES[kind]
    x, y = check.number(key + '.x', f['x']), check.number(key + '.y', f['y'])
    yaw = check.number(key + '.yaw', f.get('yaw', 0.0))
    width = check.number(key + '.width', f.get('width', default.width_m))
    depth = check.number(key + '.depth', f.get('depth', default.depth_m))
    leg_r = check.number(key + '.leg_radius', f.get('leg_radius', default.leg_radius_m))
    for name, size in (('width', width), ('depth', depth)):
        if not 0.0 < size <= MAX_FURNITURE_SIZE_M:
            check.fail('%s.%s' % (key, name), 'must be in (0, %g] m, got %r'
                       % (MAX_FURNITURE_SIZE_M, size))
    if not 0.0 < leg_r < 0.25 * min(width, depth):
        check.fail(key + '.leg_radius', 'must be > 0 and below a quarter of the smaller side '
                   '(%g m) so that the legs stand apart, got %r' % (0.25 * min(width, depth), leg_r))
    return Furniture(kind, x, y, yaw, width, depth, leg_r,
                     furniture_legs(x, y, yaw, width, depth, leg_r))


class _Checker(object):
    """Type checks that raise WorldError naming the file and the key."""

    def __init__(self, source):
        self.source = source

    def fail(self, key, message):
        raise WorldError('%s: %s: %s' % (self.source, key, message))

    def known_keys(self, key, mapping, allowed):
        unknown = sorted(str(k) for k in mapping if k not in allowed)
        if unknown:
            self.fail(key if key != '(top level)' else unknown[0],
                      'unknown key %s (allowed: %s)' % (', '.join(unknown), ', '.join(allowed)))

    def mapping(self, key, value, allowed, required=()):
        if value is None:
            self.fail(key, 'missing value')
        if not isinstance(value, dict):
            self.fail(key, 'must be a mapping with keys %s, got %r' % (', '.join(allowed), value))
        for k in value:
            if k not in allowed:
                self.fail('%s.%s' % (key, k), 'unknown key (allowed: %s)' % ', '.join(allowed))
        for k in required:
            if k not in value:
                self.fail('%s.%s' % (key, k), 'missing')
        return value

    def sequence(self, key, value):
        if value is None:
            self.fail(key, 'missing value')
        if not isinstance(value, (list, tuple)):
            self.fail(key, 'must be a list, got %r' % (value,))
        return value

    def flag(self, key, value):
        if not isinstance(value, bool):
            self.fail(key, 'must be true or false, got %r' % (value,))
        return value

    def number(self, key, value):
        if value is None:
            self.fail(key, 'missing value')
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(key, 'must be a number, got %r' % (value,))
        try:
            value = float(value)
        except OverflowError:       # an integer with hundreds of digits
            value = math.inf
        if not math.isfinite(value) or abs(value) > MAX_COORDINATE_M:
            self.fail(key, 'must be finite and within +-%g, got %r' % (MAX_COORDINATE_M, value))
        return value

    def point(self, key, value):
        if value is None:
            self.fail(key, 'missing value')
        if not isinstance(value, (list, tuple)) or len(value) != 2:
            self.fail(key, 'must be a point [x, y], got %r' % (value,))
        return (self.number(key + '[0]', value[0]), self.number(key + '[1]', value[1]))
