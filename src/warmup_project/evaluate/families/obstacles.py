"""Obstacle scenes: reach a goal through obstacles. Every scene is passable for the robot's
body plus PASS_MARGIN_M (a search on evaluate/grid.py's free grid), and its shortest free
path is written into the task (extra.shortest_path_m) to judge the path length by.

Families:
  round    random round obstacles between the start and a goal 3 to 4.5 m ahead (up to
           1 m to either side), one of them dead ahead, in a room around the field
  clutter  a room with partition walls, boxes and tables (four thin legs), the goal out of
           sight behind a partition or a box
  barn     grid worlds grown by a cellular automaton, as in the BARN benchmark
           (Perille et al., 2020), scaled to the Neato: CELL_M cells, the start on one
           side, the goal on the other
  unreachable  no way to the goal, proven by the same search with the body alone (no
           margin): the goal in a closed box, behind a doorway narrower than the robot, or
           inside a round obstacle; a few round obstacles about. The behaviour must stop and
           say so (outcome 'unreachable'), not wander (extra.unreachable in the task)
The robot starts facing +x; goal_x, goal_y are in its start frame (obstacle_avoid's params).
"""
import math

import numpy as np

from warmup_project.evaluate.families.common import (
    ROBOT_R, box, clearance, obstacle_dicts, redraw, segment_segment_distance, segments_of)
from warmup_project.evaluate.grid import FreeGrid
from warmup_project.evaluate.scene import Scene

PASS_MARGIN_M = 0.05
GOAL_CLEAR_M = 0.4          # no obstacle surface within this of the start or the goal
DURATION_S = 90.0
UNREACHABLE_DURATION_S = 150.0      # the grid learns that there is no way only by looking

# round
ROUND_GOAL_X_M = (3.0, 4.5)
ROUND_GOAL_Y_M = (-1.0, 1.0)
ROUND_COUNT = (5, 12)
ROUND_R_M = (0.08, 0.25)
ROUND_GAP_M = 0.05
ROUND_HALF_WIDTH_M = 1.5
ROUND_AHEAD_M = (0.9, 1.8)  # the obstacle dead ahead: this far along the line to the goal
ROOM_PAD_M = 1.0            # the room's walls: this far past the field

# clutter
CLUTTER_ROOM = (6.0, 4.5)   # length (x), width (y)
PARTITIONS = (1, 2)
PARTITION_GAP_M = (0.55, 1.2)   # the opening a partition leaves
BOXES = (2, 5)
BOX_SIDE_M = (0.3, 0.8)
TABLES = (0, 2)
TABLE_SIDE_M = (0.5, 0.9)
TABLE_LEG_R_M = 0.025

# barn
CELL_M = 0.15
BARN_COLS, BARN_ROWS = 30, 20      # 4.5 x 3 m
FILL = (0.30, 0.40)
SMOOTH_STEPS = (2, 4)
BIRTH, SURVIVE = 5, 3              # a cell fills with >= BIRTH filled neighbours, stays with >= SURVIVE
BARN_CLEAR_CELLS = 3               # cells kept free round the start and the goal

# unreachable (in a room of CLUTTER_ROOM)
UNREACHABLE_KINDS = ('box', 'doorway', 'inside')
SHUT_BOX_SIDE_M = (0.6, 1.2)        # the closed box round the goal
NARROW_DOOR_M = (0.1, 0.3)          # a doorway the body (0.33 m across) cannot pass
INSIDE_R_M = (0.3, 0.5)             # the round obstacle the goal is inside
UNREACHABLE_ROUND = (0, 4)          # round obstacles about, of ROUND_R_M


def _shortest(segments, obstacles, start, goal):
    grid = FreeGrid(segments, obstacles, inflate_m=ROBOT_R + PASS_MARGIN_M,
                    include=(start, goal))
    return grid.shortest_path_m(start, goal)


def _goal_scene(index, family, walls, obstacles, goal, duration_s, extra, comment):
    """The Scene of a goal task, the robot at the origin facing +x."""
    world = {'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0}, 'walls': walls}
    if obstacles:
        world['obstacles'] = obstacle_dicts(obstacles)
    return Scene('obstacles_%s_%03d' % (family, index), 'obstacles', family, world, duration_s,
                 params={'goal_x': goal[0], 'goal_y': goal[1]},
                 score={'task': 'goal', 'goal_x': goal[0], 'goal_y': goal[1]},
                 extra=extra, comment=comment)


def _scene(index, family, walls, obstacles, goal, comment):
    """A passable scene: start and goal clear, a way for the body plus PASS_MARGIN_M."""
    segs = segments_of(walls)
    if clearance((0.0, 0.0), segs, obstacles) < ROBOT_R + GOAL_CLEAR_M or \
            clearance(goal, segs, obstacles) < ROBOT_R + GOAL_CLEAR_M:
        return None
    shortest = _shortest(segs, obstacles, (0.0, 0.0), goal)
    if shortest is None:
        return None
    return _goal_scene(index, family, walls, obstacles, goal, DURATION_S,
                       {'shortest_path_m': shortest},
                       comment + ' Goal (%.2f, %.2f); shortest free path %.2f m.' % (
                           goal[0], goal[1], shortest))


def _room():
    """The clutter and unreachable families' room: (length, x0, x1, y0, y1), the robot at the
    origin 0.6 m from its back wall."""
    length, width = CLUTTER_ROOM
    return length, -0.6, length - 0.6, -width / 2.0, width / 2.0


def _round(rng, index):
    def draw():
        goal = (rng.uniform(*ROUND_GOAL_X_M), rng.uniform(*ROUND_GOAL_Y_M))
        dist = math.hypot(*goal)
        ux, uy = goal[0] / dist, goal[1] / dist
        a = rng.uniform(*ROUND_AHEAD_M)
        r = rng.uniform(*ROUND_R_M)
        obstacles = [(a * ux, a * uy, r)]
        for _ in range(rng.randint(*ROUND_COUNT) - 1):
            for _ in range(50):
                r = rng.uniform(*ROUND_R_M)
                o = (rng.uniform(0.3, goal[0] + 0.3),
                     rng.uniform(-ROUND_HALF_WIDTH_M, ROUND_HALF_WIDTH_M), r)
                if all(math.hypot(o[0] - p, o[1] - q) > r + s + ROUND_GAP_M
                       for p, q, s in obstacles):
                    obstacles.append(o)
                    break
        walls = [box(-ROOM_PAD_M, -ROUND_HALF_WIDTH_M - ROOM_PAD_M,
                     goal[0] + ROOM_PAD_M, ROUND_HALF_WIDTH_M + ROOM_PAD_M)]
        return _scene(index, 'round', walls, obstacles, goal,
                      '%d round obstacles, one dead ahead.' % len(obstacles))
    return redraw(draw, 'round obstacle field')


def _blocks_sight(segs, obstacles, a, b):
    sight = (a[0], a[1], b[0], b[1])
    return any(segment_segment_distance(sight, s) < 1e-6 for s in segs) or any(
        segment_segment_distance(sight, (ox, oy, ox, oy)) < r for ox, oy, r in obstacles)


def _clutter(rng, index):
    length, x0, x1, y0, y1 = _room()

    def draw():
        walls = [box(x0, y0, x1, y1)]
        for _ in range(rng.randint(*PARTITIONS)):
            px = rng.uniform(1.0, length - 2.0)
            gap = rng.uniform(*PARTITION_GAP_M)
            g0 = rng.uniform(y0 + 0.2, y1 - 0.2 - gap)
            if g0 - y0 > 0.1:
                walls.append([[px, y0], [px, g0]])
            if y1 - (g0 + gap) > 0.1:
                walls.append([[px, g0 + gap], [px, y1]])
        for _ in range(rng.randint(*BOXES)):
            w, h = rng.uniform(*BOX_SIDE_M), rng.uniform(*BOX_SIDE_M)
            bx, by = rng.uniform(x0 + 0.3, x1 - 0.3 - w), rng.uniform(y0 + 0.3, y1 - 0.3 - h)
            walls.append(box(bx, by, bx + w, by + h))
        obstacles = []
        for _ in range(rng.randint(*TABLES)):
            s = rng.uniform(*TABLE_SIDE_M)
            tx, ty = rng.uniform(x0 + 0.3, x1 - 0.3 - s), rng.uniform(y0 + 0.3, y1 - 0.3 - s)
            obstacles += [(tx + dx, ty + dy, TABLE_LEG_R_M) for dx in (0.0, s) for dy in (0.0, s)]
        goal = (rng.uniform(length - 2.0, x1 - 0.5), rng.uniform(y0 + 0.5, y1 - 0.5))
        segs = segments_of(walls)
        if not _blocks_sight(segs, obstacles, (0.0, 0.0), goal):
            return None
        return _scene(index, 'clutter', walls, obstacles, goal,
                      'A cluttered room: %d walls and boxes, %d table legs; the goal out of '
                      'sight.' % (len(walls) - 1, len(obstacles)))
    return redraw(draw, 'cluttered room')


def _automaton(rng):
    """A BARN-style occupancy grid (rows, cols): random fill, then smoothing steps."""
    fill = rng.uniform(*FILL)
    grid = np.array([[rng.random() < fill for _ in range(BARN_COLS)] for _ in range(BARN_ROWS)])
    for _ in range(rng.randint(*SMOOTH_STEPS)):
        padded = np.pad(grid, 1, constant_values=False).astype(int)
        neighbours = sum(np.roll(np.roll(padded, di, 0), dj, 1)
                         for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj)[1:-1, 1:-1]
        grid = np.where(grid, neighbours >= SURVIVE, neighbours >= BIRTH)
    return grid


def _cell_walls(grid, x0, y0):
    """The boundary of the filled cells as wall segments, collinear runs merged."""
    rows, cols = grid.shape
    filled = np.pad(grid, 1, constant_values=False)
    walls = []
    # horizontal edges between row i-1 and i (y = y0 + i * CELL_M)
    for i in range(rows + 1):
        run = None
        for j in range(cols + 1):
            edge = j < cols and filled[i, j + 1] != filled[i + 1, j + 1]
            if edge and run is None:
                run = j
            elif not edge and run is not None:
                walls.append([[x0 + run * CELL_M, y0 + i * CELL_M], [x0 + j * CELL_M, y0 + i * CELL_M]])
                run = None
    for j in range(cols + 1):
        run = None
        for i in range(rows + 1):
            edge = i < rows and filled[i + 1, j] != filled[i + 1, j + 1]
            if edge and run is None:
                run = i
            elif not edge and run is not None:
                walls.append([[x0 + j * CELL_M, y0 + run * CELL_M], [x0 + j * CELL_M, y0 + i * CELL_M]])
                run = None
    return walls


def _barn(rng, index):
    width_m, height_m = BARN_COLS * CELL_M, BARN_ROWS * CELL_M
    x0, y0 = -2.0 * CELL_M * BARN_CLEAR_CELLS / 2.0, -height_m / 2.0

    def draw():
        grid = _automaton(rng)
        start_row = BARN_ROWS // 2
        goal_row = rng.randrange(BARN_CLEAR_CELLS, BARN_ROWS - BARN_CLEAR_CELLS)
        c = BARN_CLEAR_CELLS
        grid[max(0, start_row - c):start_row + c, :2 * c] = False
        grid[max(0, goal_row - c):goal_row + c, -2 * c:] = False
        walls = _cell_walls(grid, x0, y0) + [box(x0 - 0.5, y0 - 0.5, x0 + width_m + 0.5,
                                                 y0 + height_m + 0.5)]
        start_y = y0 + (start_row + 0.5) * CELL_M
        # the robot at the origin: shift the world so that the start cell's centre is (0, 0)
        shift = (-(x0 + c * CELL_M), -start_y)
        walls = [[[p[0] + shift[0], p[1] + shift[1]] for p in line] for line in walls]
        goal = (x0 + width_m - c * CELL_M + shift[0],
                y0 + (goal_row + 0.5) * CELL_M + shift[1])
        return _scene(index, 'barn', walls, [], goal,
                      'A BARN-style cellular-automaton field, %.0f %% filled.'
                      % (100.0 * grid.mean()))
    return redraw(draw, 'BARN field')


def _unreachable(rng, index):
    length, x0, x1, y0, y1 = _room()

    def draw():
        kind = rng.choice(UNREACHABLE_KINDS)
        walls, obstacles = [box(x0, y0, x1, y1)], []
        goal = (rng.uniform(length - 2.5, x1 - 0.8), rng.uniform(y0 + 0.8, y1 - 0.8))
        if kind == 'box':
            w, h = rng.uniform(*SHUT_BOX_SIDE_M), rng.uniform(*SHUT_BOX_SIDE_M)
            walls.append(box(goal[0] - w / 2.0, goal[1] - h / 2.0,
                             goal[0] + w / 2.0, goal[1] + h / 2.0))
        elif kind == 'doorway':
            px = rng.uniform(1.5, goal[0] - 0.6)
            door = rng.uniform(*NARROW_DOOR_M)
            d0 = rng.uniform(y0 + 0.3, y1 - 0.3 - door)
            walls += [[[px, y0], [px, d0]], [[px, d0 + door], [px, y1]]]
        else:
            obstacles.append((goal[0], goal[1], rng.uniform(*INSIDE_R_M)))
        for _ in range(rng.randint(*UNREACHABLE_ROUND)):
            r = rng.uniform(*ROUND_R_M)
            o = (rng.uniform(0.8, x1 - 0.3), rng.uniform(y0 + 0.3, y1 - 0.3), r)
            if math.hypot(o[0], o[1]) > r + ROBOT_R + GOAL_CLEAR_M and \
                    math.hypot(o[0] - goal[0], o[1] - goal[1]) > r + 1.0:
                obstacles.append(o)
        segs = segments_of(walls)
        if clearance((0.0, 0.0), segs, obstacles) < ROBOT_R + GOAL_CLEAR_M:
            return None
        body = FreeGrid(segs, obstacles, inflate_m=ROBOT_R, include=((0.0, 0.0), goal))
        if body.shortest_path_m((0.0, 0.0), goal) is not None:
            return None                     # it must be shut even to the bare body
        return _goal_scene(
            index, 'unreachable', walls, obstacles, goal, UNREACHABLE_DURATION_S,
            {'unreachable': True},
            'No way to the goal (%.2f, %.2f): %s. It must stop and say so.' % (
                goal[0], goal[1], {'box': 'the goal is in a closed box',
                                   'doorway': 'the doorway is narrower than the robot',
                                   'inside': 'the goal is inside an obstacle'}[kind]))
    return redraw(draw, 'unreachable scene')


FAMILIES = {'round': _round, 'clutter': _clutter, 'barn': _barn, 'unreachable': _unreachable}
