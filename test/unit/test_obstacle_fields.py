"""The committed random obstacle fields are exactly what tools/gen_obstacle_fields.py makes.

Regenerates worlds/fields/ into a temporary folder with the seed and count the files name in
their headers and compares every file byte for byte; checks every field's promises (clear
start and goal, no overlap, a way through for the robot) and that the simulator loads it.
"""
import filecmp
import importlib.util
import math
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIELDS = os.path.join(ROOT, 'worlds', 'fields')
TOOL = os.path.join(ROOT, 'tools', 'gen_obstacle_fields.py')
HEADER = re.compile(r'--seed (\d+) --count (\d+)')


def load_tool():
    spec = importlib.util.spec_from_file_location('gen_obstacle_fields', TOOL)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def committed():
    out = []
    for dirpath, _, files in os.walk(FIELDS):
        out += [os.path.relpath(os.path.join(dirpath, f), FIELDS) for f in files]
    return sorted(out)


def seed_and_count():
    with open(os.path.join(FIELDS, 'field_01.yaml')) as f:
        m = HEADER.search(f.readline())
    assert m, 'field_01.yaml has no generator header'
    return int(m.group(1)), int(m.group(2))


def test_at_least_twenty_fields_are_committed():
    seed, count = seed_and_count()
    assert count >= 20
    assert len([f for f in committed() if f.startswith('field_')]) == count


def test_generator_reproduces_the_committed_fields_byte_for_byte(tmp_path):
    seed, count = seed_and_count()
    subprocess.check_call([sys.executable, TOOL, '--seed', str(seed), '--count', str(count),
                           '--out', str(tmp_path)], stdout=subprocess.DEVNULL)
    made = sorted(os.path.relpath(os.path.join(d, f), str(tmp_path))
                  for d, _, fs in os.walk(str(tmp_path)) for f in fs)
    assert made == committed()
    for rel in made:
        assert filecmp.cmp(os.path.join(FIELDS, rel), os.path.join(str(tmp_path), rel),
                           shallow=False), '%s differs from the generator' % rel


def test_every_field_keeps_the_generator_promises_and_loads_in_the_simulator():
    gen = load_tool()
    world_mod = pytest.importorskip('warmup_project.world')
    yaml = pytest.importorskip('yaml')
    seed, count = seed_and_count()
    for index in range(1, count + 1):
        name = gen.field_name(index)
        world = world_mod.load_world(os.path.join(FIELDS, name + '.yaml'))
        with open(os.path.join(FIELDS, 'goals', name + '.yaml')) as f:
            goal = yaml.safe_load(f)
        gx, gy = goal['goal_x'], goal['goal_y']
        obstacles = [tuple(o) for o in world.obstacles]
        assert tuple(world.robot_start) == (0.0, 0.0, 0.0)
        for x, y, r in obstacles:
            assert math.hypot(x, y) - r >= gen.CLEAR_M - 1e-9, name
            assert math.hypot(x - gx, y - gy) - r >= gen.CLEAR_M - 1e-9, name
        for i, a in enumerate(obstacles):
            for b in obstacles[i + 1:]:
                assert math.hypot(a[0] - b[0], a[1] - b[1]) >= a[2] + b[2], name
        assert any(gen.blocks_line(o, (gx, gy)) for o in obstacles), name
        assert gen.path_exists(obstacles, (gx, gy)), name


def test_path_check_refuses_a_wall_of_obstacles():
    gen = load_tool()
    wall = [(1.5, 0.35 * k, 0.2) for k in range(-4, 5)]      # y -1.4 .. 1.4, gaps 5 cm
    assert not gen.path_exists(wall, (3.0, 0.0))
    assert gen.path_exists(wall[:3] + wall[6:], (3.0, 0.0))  # a 1 m hole in it
