"""The parts of the person tracker's rewrite: the scoring against a reference
(tools/person_reference.py), the background memory (perception/background.py), close legs
and legs in line (perception/legs.py, perception/wall_runs.py)."""
import math

import numpy as np
import pytest

from warmup_project.perception import background as B
from warmup_project.perception import legs as L
from warmup_project.perception import wall_runs as W
from warmup_project.tools import person_reference as R

NOISE_M = 0.005                # the Neato's range noise, about
ARC_RAD = 0.6                  # the half-angle of a leg seen from the laser (of its 90 deg)

CSV = """t,x_m,y_m,state,note
0.10,1.000,0.000,person,seen
0.30,1.000,0.100,person,interpolated
0.50,,,unknown,gap
0.70,0.100,-1.000,person,seen
0.90,3.000,0.000,person,seen
1.10,1.000,0.000,person,seen
"""


@pytest.fixture
def reference(tmp_path):
    path = tmp_path / 'run.person.csv'
    path.write_text(CSV)
    return str(path)


def test_reference_rows_are_read_with_unknown_as_none(reference):
    rows = R.read_reference(reference)
    assert [r.t for r in rows] == [0.1, 0.3, 0.5, 0.7, 0.9, 1.1]
    assert rows[2].xy is None and rows[2].state == R.UNKNOWN
    assert rows[1].xy == (1.0, 0.1) and rows[1].note == 'interpolated'


def test_only_known_rows_in_front_are_scored(reference):
    assert R.in_front((1.0, 0.0)) and not R.in_front((0.1, -1.0))   # beside the robot
    assert not R.in_front((3.0, 0.0)) and not R.in_front((0.2, 0.0))  # too far, too near
    run = [(0.1, (1.1, 0.0)), (0.3, (1.0, 0.6)), (0.5, None), (0.7, None), (0.9, None),
           (1.1005, None)]
    s = R.score_run(run, R.read_reference(reference))
    assert (s.scored, s.right, s.wrong, s.silent, s.unmatched) == (3, 1, 1, 1, 0)
    assert s.right_share == pytest.approx(1 / 3) and s.wrong_share == pytest.approx(1 / 3)
    assert 'right 33.3 %, wrong 33.3 %' in R.format_score(s, 'run')


def test_a_reference_row_without_a_scan_counts_as_silent(reference):
    s = R.score_run([(0.1, (1.0, 0.0))], R.read_reference(reference))
    assert (s.scored, s.right, s.unmatched) == (3, 1, 2)
    assert R.score_run([], R.read_reference(reference)).unmatched == 3


def test_bag_report_rows_are_scored_the_same(reference):
    rows = [{'t': 0.1, 'person_x_m': 1.05, 'person_y_m': 0.0},
            {'t': 0.3, 'person_x_m': '', 'person_y_m': ''},
            {'t': 1.1, 'person_x_m': 2.0, 'person_y_m': 0.0}]
    s = R.score_report_rows(rows, reference)
    assert (s.scored, s.right, s.wrong, s.silent) == (3, 1, 1, 1)


# --- the background -------------------------------------------------------------------------

def arc(cx, cy, r=0.06, n=5, origin=(0.0, 0.0)):
    """n points on the half of a circle that faces origin."""
    face = math.atan2(origin[1] - cy, origin[0] - cx)
    a = face + np.linspace(-ARC_RAD, ARC_RAD, n)
    return np.column_stack((cx + r * np.cos(a), cy + r * np.sin(a)))


def wall(x, y0, y1, step=0.03):
    y = np.arange(y0, y1, step)
    return np.column_stack((np.full(len(y), x), y))


def test_what_stays_put_is_static_and_what_came_is_moving():
    memory = B.StaticBackground()
    rng = np.random.default_rng(1)
    origin = (0.0, 0.0)
    chair = arc(1.0, 0.5)
    for k in range(10):                             # 2 s of a chair leg before a wall
        seen = np.vstack((chair, wall(2.0, -1.5, 1.5)))
        memory.add(0.2 * k, origin, seen + rng.normal(0.0, NOISE_M, seen.shape))
    leg = arc(1.0, -0.5)                            # a leg where the wall was seen behind
    static, moving = memory.evidence(2.0, np.vstack((chair, leg)))
    assert np.all(static[:len(chair)]) and not np.any(moving[:len(chair)])
    assert np.all(moving[len(chair):]) and not np.any(static[len(chair):])


def test_a_missing_beam_says_nothing_and_excluded_points_stay_out():
    memory = B.StaticBackground()
    leg = arc(1.0, 0.0)
    for k in range(10):                             # a person standing, kept out of memory
        memory.add(0.2 * k, (0.0, 0.0), leg + 0.001 * k,
                   exclude=np.ones(len(leg), dtype=bool))
    static, moving = memory.evidence(2.0, leg)
    assert not np.any(static) and not np.any(moving)
    assert memory.evidence(2.0, np.zeros((0, 2)))[0].shape == (0,)


def test_the_beams_beside_a_point_count_as_far_as_registration_may_be_off():
    # the memory saw one return per scan, on the beam 2 deg to the left of the point's: within
    # the registration error, so it was seen there (static)...
    memory = B.StaticBackground()
    r, off = 1.0, 2.0 * B.BIN_RAD
    seen_there = np.array([[r * math.cos(off), r * math.sin(off)]])
    for k in range(10):
        memory.add(0.2 * k, (0.0, 0.0), seen_there * (1.0 + 0.001 * k))  # no repeated sweep
    static, moving = memory.evidence(2.0, np.array([[r, 0.0]]))
    assert static.tolist() == [True] and moving.tolist() == [False]
    # ...but not from 20 deg away: nothing was seen there
    far = np.array([[r * math.cos(20 * off), r * math.sin(20 * off)]])
    assert memory.evidence(2.0, far)[0].tolist() == [False]
    # a beam that went beyond the point, beside one that stopped at it, did not see through
    memory = B.StaticBackground()
    beyond = np.array([[2.0, 0.0], [r * math.cos(off), r * math.sin(off)]])
    for k in range(10):
        memory.add(0.2 * k, (0.0, 0.0), beyond * (1.0 + 0.001 * k))
    assert memory.evidence(2.0, np.array([[r, 0.0]]))[1].tolist() == [False]
    # with nothing beside it, it did
    memory = B.StaticBackground()
    for k in range(10):
        memory.add(0.2 * k, (0.0, 0.0), beyond[:1] * (1.0 + 0.001 * k))
    assert memory.evidence(2.0, np.array([[r, 0.0]]))[1].tolist() == [True]


def test_the_memory_is_short_and_starts_afresh_when_time_goes_back():
    memory = B.StaticBackground()
    for k in range(40):
        memory.add(0.2 * k, (0.0, 0.0), arc(1.0, 0.0) + 0.001 * (k % 2))
    assert len(memory) <= int(B.MEMORY_S / 0.2) + 1
    memory.add(7.9, (0.0, 0.0), arc(1.0, 0.0) + 0.001)   # the same sweep again: not kept
    assert len(memory) == int(B.MEMORY_S / 0.2) + 1
    memory.add(1.0, (0.0, 0.0), arc(1.0, 0.0))
    assert len(memory) == 1


# --- legs -----------------------------------------------------------------------------------

def test_a_close_leg_of_one_to_four_points_is_a_candidate():
    # at 0.3 to 0.6 m the Neato shows 1 to 4 points of a leg: each is still a candidate
    for r in (0.3, 0.45, 0.6):
        for n in (1, 2, 3, 4):
            cands, _, _, _ = L.detect(arc(r, 0.0, n=n, origin=W.SENSOR_XY))
            legs = [c for c in cands if c.kind == L.LEG]
            assert len(legs) == 1, (r, n)
            assert math.hypot(legs[0].x_m - r, legs[0].y_m) < L.LEG_RADIUS_M + 0.02


def test_two_legs_mid_stride_in_line_are_no_wall():
    # two legs 0.55 m apart whose arcs happen to line up: a straight run with one gap
    a = np.column_stack((np.full(6, 0.7), np.linspace(-0.45, -0.33, 6)))
    b = np.column_stack((np.full(6, 0.7), np.linspace(0.10, 0.22, 6)))
    mask, walls = W.find_walls(L.sort_by_bearing(np.vstack((a, b))))
    assert walls == [] and not np.any(mask)
    # a wall seen in three pieces is one
    c = np.column_stack((np.full(6, 0.7), np.linspace(0.5, 0.62, 6)))
    mask, walls = W.find_walls(L.sort_by_bearing(np.vstack((a, b, c))))
    assert len(walls) == 1 and np.all(mask)


def test_walls_are_the_same_whatever_the_cheap_test_chunk(monkeypatch):
    # the cheap test is put to the hypotheses a chunk at a time; each hypothesis's test is its
    # own, so the walls found are those of one test of them all (rooms with clutter, noise)
    rng = np.random.RandomState(3)
    scans = []
    for _ in range(40):
        pts = []
        for _ in range(rng.randint(1, 5)):                 # walls at random
            p0, angle = rng.uniform(-3, 3, 2), rng.uniform(0, math.pi)
            t = np.sort(rng.uniform(0, rng.uniform(0.3, 3.0), rng.randint(3, 40)))
            pts.append(p0 + np.outer(t, (math.cos(angle), math.sin(angle))))
        for _ in range(rng.randint(0, 8)):                 # legs and clutter
            pts.append(rng.uniform(-2, 2, 2) + rng.normal(0, 0.04, (rng.randint(1, 6), 2)))
        xy = np.vstack(pts) + rng.normal(0, 0.01, (sum(len(p) for p in pts), 2))
        scans.append(L.sort_by_bearing(xy))
    chunked = [W.find_walls(xy) for xy in scans]
    monkeypatch.setattr(W, 'CHEAP_TEST_CHUNK', W.WALL_TRIES)
    for xy, (mask, walls) in zip(scans, chunked):
        all_mask, all_walls = W.find_walls(xy)
        assert np.array_equal(mask, all_mask) and walls == all_walls
    assert sum(len(w) for _, w in chunked) > 40            # the scans do hold walls
