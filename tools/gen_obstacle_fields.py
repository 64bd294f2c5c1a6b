#!/usr/bin/python3
"""Writes seeded random obstacle fields for ObstacleAvoid: worlds the simulator loads.

    gen_obstacle_fields.py --seed S --count N --out DIR

writes DIR/field_01.yaml ... DIR/field_NN.yaml (simulator worlds) and DIR/goals/field_NN.yaml
(the goal as the controller's params `goal_x`, `goal_y`, for <rosparam file=...>). The goal is
also written in each world's header comment, since the world loader refuses unknown keys.

Each field: the robot at the origin facing +x; a goal GOAL_DIST_M ahead (GOAL_LATERAL_M to
either side); OBSTACLE_COUNT round obstacles of OBSTACLE_R_M between them, none nearer than
CLEAR_M to the start or the goal (surface distance), none touching another; at least one across
the straight line to the goal (or the field would be no test); and a free path for a disc of the
robot's radius plus PATH_MARGIN_M from start to goal through the field itself (|y| within
FIELD_HALF_WIDTH_M, x from BOX_PAD_M behind the start to BOX_PAD_M past the goal; checked on a
PATH_GRID_M grid), so that going round the whole field does not count; else the field is drawn
again. The same seed gives the same files,
byte for byte (Python's random.Random, values rounded to the millimetre before any check).
"""
import argparse
import math
import os
import random
import sys
from collections import deque

ROBOT_RADIUS_M = 0.165          # neato.ROBOT_RADIUS_M (this script runs without the package)
GOAL_DIST_M = (3.0, 4.0)
GOAL_LATERAL_M = (-0.6, 0.6)
OBSTACLE_COUNT = (5, 9)
OBSTACLE_R_M = (0.10, 0.25)
FIELD_HALF_WIDTH_M = 1.3        # obstacles' centres within this of the x axis
FIELD_START_M = 0.3             # and between this and the goal's x plus FIELD_END_PAST_M
FIELD_END_PAST_M = 0.3
CLEAR_M = 0.5                   # no obstacle surface within this of the start or the goal
MIN_GAP_M = 0.05                # between two obstacles' surfaces
PATH_MARGIN_M = 0.15            # the path must fit a disc of the robot's radius plus this
PATH_GRID_M = 0.05
BOX_PAD_M = 0.5                 # the path stays within this behind the start and past the goal
MAX_TRIES = 10000               # draws per field before giving up
DIGITS = 3                      # millimetres
FIELD_SEED_STRIDE = 1000        # field i of seed S draws from random.Random(S * stride + i)
DEFAULT_SEED = 1
DEFAULT_COUNT = 20


def _r(x):
    return round(x, DIGITS)


def blocks_line(obstacle, goal):
    """True when the obstacle, grown by the robot's radius, crosses the segment start -> goal."""
    x, y, r = obstacle
    gx, gy = goal
    t = max(0.0, min(1.0, (x * gx + y * gy) / (gx * gx + gy * gy)))
    return math.hypot(x - t * gx, y - t * gy) < r + ROBOT_RADIUS_M


def path_exists(obstacles, goal):
    """A 4-connected grid search for a robot-sized disc (plus margin) from the start to the goal,
    inside the field's box (|y| <= FIELD_HALF_WIDTH_M, BOX_PAD_M behind the start and past the
    goal)."""
    inflate = ROBOT_RADIUS_M + PATH_MARGIN_M
    x0, x1 = min(0.0, goal[0]) - BOX_PAD_M, max(0.0, goal[0]) + BOX_PAD_M
    y0, y1 = -FIELD_HALF_WIDTH_M, FIELD_HALF_WIDTH_M
    nx, ny = int((x1 - x0) / PATH_GRID_M) + 1, int((y1 - y0) / PATH_GRID_M) + 1

    def free(i, j):
        px, py = x0 + i * PATH_GRID_M, y0 + j * PATH_GRID_M
        return all(math.hypot(px - ox, py - oy) > r + inflate for ox, oy, r in obstacles)

    def cell(p):
        return int(round((p[0] - x0) / PATH_GRID_M)), int(round((p[1] - y0) / PATH_GRID_M))

    start, target = cell((0.0, 0.0)), cell(goal)
    if not (free(*start) and free(*target)):
        return False
    seen = {start}
    queue = deque([start])
    while queue:
        i, j = queue.popleft()
        if (i, j) == target:
            return True
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (i + di, j + dj)
            if 0 <= n[0] < nx and 0 <= n[1] < ny and n not in seen and free(*n):
                seen.add(n)
                queue.append(n)
    return False


def draw_field(rng):
    """(goal (x, y), obstacles [(x, y, r)]) satisfying every rule, from rng."""
    for _ in range(MAX_TRIES):
        goal = (_r(rng.uniform(*GOAL_DIST_M)), _r(rng.uniform(*GOAL_LATERAL_M)))
        count = rng.randint(*OBSTACLE_COUNT)
        obstacles = []
        for _ in range(MAX_TRIES):
            if len(obstacles) == count:
                break
            o = (_r(rng.uniform(FIELD_START_M, goal[0] + FIELD_END_PAST_M)),
                 _r(rng.uniform(-FIELD_HALF_WIDTH_M, FIELD_HALF_WIDTH_M)),
                 _r(rng.uniform(*OBSTACLE_R_M)))
            x, y, r = o
            if math.hypot(x, y) - r < CLEAR_M or math.hypot(x - goal[0], y - goal[1]) - r < CLEAR_M:
                continue
            if any(math.hypot(x - a, y - b) < r + c + MIN_GAP_M for a, b, c in obstacles):
                continue
            obstacles.append(o)
        if len(obstacles) < count:
            continue
        if not any(blocks_line(o, goal) for o in obstacles):
            continue
        if path_exists(obstacles, goal):
            return goal, obstacles
    raise RuntimeError('no field satisfies the rules in %d draws' % MAX_TRIES)


def field_name(index):
    return 'field_%02d' % index


def world_text(index, seed, count, goal, obstacles):
    lines = [
        '# Random obstacle field %d of %d, written by tools/gen_obstacle_fields.py --seed %d '
        '--count %d; do not edit.' % (index, count, seed, count),
        '# GOAL: (%.3f, %.3f) in the world frame, i.e. goal_x %.3f, goal_y %.3f relative to the '
        'start' % (goal[0], goal[1], goal[0], goal[1]),
        '# (the robot starts at the origin facing +x); the same goal is in goals/%s.yaml.'
        % field_name(index),
        'robot: {x: 0.0, y: 0.0, yaw: 0.0}',
        'obstacles:',
    ]
    lines += ['  - {x: %.3f, y: %.3f, r: %.3f}' % o for o in obstacles]
    return '\n'.join(lines) + '\n'


def goal_text(index, goal):
    return ('# The goal of %s.yaml, relative to the robot start: params for obstacle_avoid.\n'
            'goal_x: %.3f\ngoal_y: %.3f\n' % (field_name(index), goal[0], goal[1]))


def generate(seed, count):
    """{relative path: file text} of every file for (seed, count)."""
    files = {}
    for index in range(1, count + 1):
        goal, obstacles = draw_field(random.Random(seed * FIELD_SEED_STRIDE + index))
        files[field_name(index) + '.yaml'] = world_text(index, seed, count, goal, obstacles)
        files[os.path.join('goals', field_name(index) + '.yaml')] = goal_text(index, goal)
    return files


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--seed', type=int, default=DEFAULT_SEED)
    parser.add_argument('--count', type=int, default=DEFAULT_COUNT)
    parser.add_argument('--out', required=True, help='directory to write the fields into')
    args = parser.parse_args(argv)
    if args.count < 1 or args.seed < 0:
        parser.error('--count must be >= 1 and --seed >= 0')
    for rel, text in sorted(generate(args.seed, args.count).items()):
        path = os.path.join(args.out, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w', newline='\n') as f:
            f.write(text)
    print('wrote %d fields to %s' % (args.count, args.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
