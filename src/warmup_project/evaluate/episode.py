"""One scene, one run: build the behaviour in lockstep, run it, judge it.

run_scene(scene, method=None, seed=0, sim_params=None) returns a plain dict (JSON-ready):
  name, behaviour, family, method, seed, success (bool), why (the failed criteria),
  figures (the scorer's), extra (the family's own figures), path ([t, x, y] of the robot,
  world frame, 5 Hz), person ([t, x, y]), others ([t, [[x, y] of each other walker]]),
  sim_s, wall_s
The success criteria (CRITERIA) are the targets of the evaluator's issue:
  square     closure_error_m <= 0.05, every side within SQUARE_SIDE_M of side_m and every
             corner between them within SQUARE_CORNER_DEG of a quarter turn (a drive out
             and back closes too)
  wall       wall_within_band_fraction >= 0.95, no touch
  person     person_within_band_fraction >= 0.90, no touch (fast walkers: the track kept:
             the follower's estimate within TRACK_M of the person while they are within
             TRACK_REACH_M, never off them for longer than score.LOSS_S;
             in the band at the end of every pause); in a world with other walkers
             (family distractor), never on one of them: the estimate within TRACK_M of
             another walker and further than that from the person for longer than ON_OTHER_S
             at a time, nor for more than ON_OTHER_TOTAL_S in all (flicking to and fro)
  obstacles  outcome 'done' and within 0.2 m of the goal at the end by ground truth, no
             touch, min clearance >= 0.05 m; in a scene with no way to the goal (family
             unreachable): outcome 'unreachable', then standing still (under STILL_M over
             the AFTER_DONE_S after it), no touch
  fsm        every press during PERSON_FOLLOW gives DRIVE_SQUARE (within PRESS_ANSWER_S)
             then PERSON_FOLLOW again, the square driven and the person found again; every
             DRIVE_SQUARE, pressed or not, ends in PERSON_FOLLOW (unless it began in the
             scene's last SQUARE_MAX_S); no touch
"""
import math
import time

from warmup_project import score
from warmup_project.geometry import to_parent
from warmup_project.controllers.base import DONE, PREEMPTED, UNREACHABLE
from warmup_project.controllers.drive_square import DriveSquare
from warmup_project.controllers.obstacle_avoid import ObstacleAvoid
from warmup_project.controllers.person_follow import PersonFollow
from warmup_project.controllers.wall_follow import WallFollow
from warmup_project.evaluate.grid import FreeGrid
from warmup_project.evaluate.lockstep import Lockstep, quiet_ros_logging
from warmup_project.params import read_params

SQUARE_CLOSURE_M = 0.05
SQUARE_SIDE_M = 0.05            # square: each side this near side_m...
SQUARE_CORNER_DEG = 5.0         # ...and each corner this near a quarter turn
SQUARE_CORNER_TURN_DEG = 90.0
WALL_BAND_FRACTION = 0.95
PERSON_BAND_FRACTION = 0.90
GOAL_M = 0.2
SQUARE_DRIVEN_SHARE = 0.9       # fsm: a square's cycle counts when this much of it was driven
SQUARE_CLOSED_M = 0.1           # ...and it ended this near where it began
WALL_DRIVEN_SHARE = 0.5         # wall: the robot drives on at least this share of its cruise
REFIND_S = 20.0                 # ...and the follower had the person again within this
TRACK_M = 0.3                   # fast walkers: an estimate this near the person is on them
TRACK_REACH_M = 2.0             # ...judged while they are this near the robot (the follower's
                                # window is 2 m deep: a walker who outruns it is out of reach)
ON_OTHER_S = 1.0                # person: on another walker this long is following the wrong one
ON_OTHER_TOTAL_S = 2.0          # ...and so is this long in all, in shorter stretches
PRESS_ANSWER_S = 1.0            # fsm: a press while following starts the square within this
SQUARE_MAX_S = 40.0             # fsm: a square begun this near the end need not have ended
CLEARANCE_M = 0.05
STILL_M = 0.02                  # an unreachable goal: the robot moves less than this after it
PATH_PERIOD_S = 0.2             # the path kept for the picture
AFTER_DONE_S = 1.0              # the world runs on this long after a behaviour ends
CONTROLLERS = {'square': DriveSquare, 'wall': WallFollow, 'person': PersonFollow,
               'obstacles': ObstacleAvoid}


def methods(behaviour):
    """The values of the behaviour's `method` param (() if its controller has none): person
    has 'baseline', the original 2017 method; obstacles 'field' and 'field2017' (the
    original); wall has 'corners'."""
    for param in getattr(CONTROLLERS.get(behaviour), 'PARAMS', ()):
        if param.name == 'method':
            return tuple(param.choices)
    return ()


class _Recorder(object):
    """A probe: the robot's true path and the person's, every PATH_PERIOD_S; given a
    controller to watch (watch), also where its person estimate (base_link) lies in the
    world, by the robot's true pose (None while it has none)."""

    def __init__(self):
        self.path, self.person, self.estimate, self.next_s = [], [], [], 0.0
        self.others = []            # [t, [[x, y] of each other walker]]
        self.watch = None

    def __call__(self, runner):
        t = runner.core.now_s
        if t + 1e-9 < self.next_s:
            return
        self.next_s += PATH_PERIOD_S
        pose = runner.core.robot.pose
        self.path.append([round(t, 3), round(pose.x, 4), round(pose.y, 4)])
        person = runner.core.person
        if person is not None:
            self.person.append([round(t, 3), round(person.x, 4), round(person.y, 4)])
        if runner.core.others:
            self.others.append([round(t, 3), [[round(o.x, 4), round(o.y, 4)]
                                              for o in runner.core.others]])
        if self.watch is not None:
            seen = getattr(self.watch, 'person', None)
            if seen is None:
                self.estimate.append([round(t, 3), None, None])
            else:
                x, y = to_parent(pose, seen.xy)
                self.estimate.append([round(t, 3), round(x, 4), round(y, 4)])


def score_config(scene, world):
    fields = dict(scene.score)
    fields.setdefault('task', 'any')
    return score.ScoreConfig(segments=world.segments, obstacles=world.obstacles,
                             start_pose=tuple(world.robot_start), **fields)


def _events(scene):
    out = []
    for e in scene.events:
        if e.get('press_bump'):
            out.append((float(e['at_s']), lambda runner: runner.core.press_bump()))
    return out


def run_scene(scene, method=None, seed=0, sim_params=None):
    """sim_params: more of SimCore's params (odom_start, faults...), beside the seed and the
    scene's own (scene.sim), which they override."""
    quiet_ros_logging()
    world = scene.world()
    params = dict(scene.params)
    if method is not None:
        if method not in methods(scene.behaviour):
            raise ValueError('%s has no method %r' % (scene.behaviour, method))
        params['method'] = method
    recorder = _Recorder()
    outcome = ended_s = None
    runner = Lockstep(world, sim_params=dict(scene.sim, **dict(sim_params or {}, seed=seed)),
                      duration_s=scene.duration_s,
                      score_config=score_config(scene, world), events=_events(scene),
                      probes=[recorder], params={'~' + k: v for k, v in params.items()})
    start = time.perf_counter()
    if scene.behaviour == 'fsm':
        import smach
        from warmup_project import fsm
        quiet = lambda *args: None      # noqa: E731  (smach's loggers, for hundreds of runs)
        smach.set_loggers(quiet, quiet, quiet, quiet)
        machine = fsm.WarmupMachine(read_params(fsm.PARAMS, runner.io.get_param), io=runner.io)
        recorder.watch = machine.follow     # where its follower puts the person
        runner.run(machine.run)
    else:
        controller = CONTROLLERS[scene.behaviour](io=runner.io)
        if scene.behaviour == 'person':
            recorder.watch = controller
        outcome = runner.run(controller.run)
        ended_s = runner.now_s()
        if outcome != PREEMPTED:
            runner.advance_to(min(scene.duration_s, runner.now_s() + AFTER_DONE_S))
    wall_s = time.perf_counter() - start
    figures = runner.scorer.figures()
    extra = {} if outcome is None else {'outcome': outcome, 'ended_s': round(ended_s, 3)}
    why = JUDGES[scene.behaviour](scene, figures, extra, runner, recorder)
    return {'name': scene.name, 'behaviour': scene.behaviour, 'family': scene.family,
            'method': method or 'default', 'seed': seed, 'success': not why, 'why': why,
            'figures': figures, 'extra': extra, 'path': recorder.path,
            'person': recorder.person, 'others': recorder.others,
            'sim_s': round(runner.core.now_s, 3),
            'wall_s': round(wall_s, 3), 'world': scene.world_path}


# --- the judges: each returns the list of criteria not met ----------------------------------

def _touch(figures):
    touches = figures.get('touches')
    return ['touched something %d times' % touches] if touches else []


def _judge_square(scene, f, extra, runner, rec):
    """Closed within SQUARE_CLOSURE_M, and driven (SQUARE_DRIVEN_SHARE of its perimeter: a
    robot that never moved, or gave its square up at the start, closes it perfectly)."""
    why = _touch(f)
    c = f['closure_error_m']
    if c is None or c > SQUARE_CLOSURE_M:
        why.append('closure %s m > %g m' % (c, SQUARE_CLOSURE_M))
    sides, side_m = _param(scene, DriveSquare, 'sides'), _param(scene, DriveSquare, 'side_m')
    perimeter_m = sides * side_m
    if f['path_length_m'] < SQUARE_DRIVEN_SHARE * perimeter_m:
        why.append('drove %.2f m of the %.2f m square' % (f['path_length_m'], perimeter_m))
    # its shape: a drive out and back, or a smaller square, can close and be long enough
    got = f.get('sides_m') or []
    if len(got) != sides or any(abs(s - side_m) > SQUARE_SIDE_M for s in got):
        why.append('sides %s m, not %d of %g m' % (got, sides, side_m))
    # DriveSquare turns a quarter at every corner (sides 8: two laps); the turn after the last
    # side only brings the heading back round (with a square fitted off straight on, it may
    # be half a turn or none), so it is no corner of the shape
    bad = [a for a in (f.get('corners_deg') or [])[:max(int(round(sides)) - 1, 0)]
           if abs(abs(a) - SQUARE_CORNER_TURN_DEG) > SQUARE_CORNER_DEG]
    if bad:
        why.append('corners of %s deg, not %g' % (bad, SQUARE_CORNER_TURN_DEG))
    return why


def _judge_wall(scene, f, extra, runner, rec):
    """In band on the judged straights, no touch, and driven on: at least WALL_DRIVEN_SHARE
    of the way the cruising speed covers in the run (a follower that stops, or turns on the
    spot in a corner, has few judged samples, all of them in band)."""
    why = _touch(f)
    band = f['wall_within_band_fraction']
    if band is None or band < WALL_BAND_FRACTION:
        why.append('in band %s < %g' % (band, WALL_BAND_FRACTION))
    want_m = WALL_DRIVEN_SHARE * _param(scene, WallFollow, 'linear_mps') * f['duration_s']
    if f['path_length_m'] < want_m:
        why.append('drove %.2f m, less than %.2f m' % (f['path_length_m'], want_m))
    return why


def _judge_person(scene, f, extra, runner, rec):
    why = _touch(f)
    if scene.family == 'fast':
        extra.update(_pause_figures(scene, f, rec))
        extra.update(_track_figures(scene, rec))
        if extra['track_losses']:
            why.append('lost the track %d times' % extra['track_losses'])
        if extra['pauses_closed'] < extra['pauses']:
            why.append('closed the gap at %d of %d pauses' % (extra['pauses_closed'],
                                                              extra['pauses']))
        return why
    band = f['person_within_band_fraction']
    if band is None or band < PERSON_BAND_FRACTION:
        why.append('in band %s < %g' % (band, PERSON_BAND_FRACTION))
    if rec.others:
        extra.update(_other_figures(rec))
        if extra['on_other'] or extra['on_other_s'] > ON_OTHER_TOTAL_S:
            why.append('followed another walker %d times (%.1f s in all)'
                       % (extra['on_other'], extra['on_other_s']))
    return why


def _other_figures(rec):
    """Worlds with other walkers: on_other, the times the follower's estimate was on one of
    them (within TRACK_M, and further than that from the person) for longer than ON_OTHER_S;
    on_other_s, the seconds it was on one in all."""
    person = {p[0]: p for p in rec.person}
    others = {o[0]: o[1] for o in rec.others}
    t, on = [], []
    for e in rec.estimate:
        q, near = person.get(e[0]), others.get(e[0])
        if q is None or near is None:
            continue
        t.append(e[0])
        on.append(e[1] is not None and
                  math.hypot(e[1] - q[1], e[2] - q[2]) > TRACK_M and
                  min(math.hypot(e[1] - x, e[2] - y) for x, y in near) <= TRACK_M)
    return {'on_other': score.count_excursions(t, on, ON_OTHER_S),
            'on_other_s': round(PATH_PERIOD_S * sum(on), 2)}


def _track_figures(scene, rec):
    """Fast walkers: is the follower's estimate on the person while they are within its
    reach (TRACK_REACH_M of the robot)? track_losses: the times it was not (no estimate, or
    one more than TRACK_M from the person) for longer than score.LOSS_S, from the first
    sample it was or the end of the person's first wait, whichever comes first; track_share:
    the share of the in-reach samples it was, from then."""
    robot = {p[0]: p for p in rec.path}
    person = {p[0]: p for p in rec.person}
    t, off = [], []
    for e in rec.estimate:
        r, q = robot.get(e[0]), person.get(e[0])
        if r is None or q is None or math.hypot(q[1] - r[1], q[2] - r[2]) > TRACK_REACH_M:
            continue
        t.append(e[0])
        off.append(e[1] is None or math.hypot(e[1] - q[1], e[2] - q[2]) > TRACK_M)
    if not t:
        return {'track_losses': 0, 'track_share': None}
    # from the first sample on the person, as the band's share counts from the first sample in
    # the band, but from the end of the person's first wait at the latest: finding them while
    # they stand for it is no loss, a search that runs on past it is
    wait_s = _first_wait_s(scene)
    start = next((i for i, o in enumerate(off) if not o or t[i] - t[0] >= wait_s), None)
    if start:
        t, off = t[start:], off[start:]
    # a loss is counted within a stretch in reach: two moments off at the edge of reach, the
    # person out of it for longer than LOSS_S in between, are no loss of the time between
    # (out of reach for moments, a loss runs on)
    cuts = [0] + [i for i in range(1, len(t)) if t[i] - t[i - 1] > score.LOSS_S] + [len(t)]
    losses = sum(score.count_excursions(t[a:b], off[a:b], score.LOSS_S)
                 for a, b in zip(cuts, cuts[1:]))
    return {'track_losses': losses, 'track_share': round(1.0 - sum(off) / float(len(off)), 4)}


def _first_wait_s(scene):
    """How long the scene's person stands at their first place (the time to be found)."""
    from warmup_project.evaluate.families.person import START_WAIT_S
    try:
        return float(scene.world_data['person']['path'][0][2])
    except (AttributeError, KeyError, IndexError, TypeError, ValueError):
        return START_WAIT_S


def _pause_figures(scene, f, rec):
    """Fast walkers: at the end of each pause (the person still for its last second; their
    last stop too, if the run ends in one as long as the family's shortest pause), is the
    robot in the band? The person's
    wait before their first leg (START_WAIT_S, the time the follower has to find them) is
    no pause: the robot starts START_AHEAD_M behind them."""
    cfg = score.ScoreConfig()
    band_hi = cfg.follow_m + cfg.band_m
    still, closed, pauses = 0.0, 0, 0
    robot = {p[0]: p for p in rec.path}
    walked = False              # the wait before the first leg is the time to be found, no pause
    for a, b in zip(rec.person[:-1], rec.person[1:]):
        moved = math.hypot(b[1] - a[1], b[2] - a[2])
        if moved < 1e-3:
            still += b[0] - a[0]
            continue
        if walked and still >= 1.0 and a[0] in robot:
            pauses += 1
            r = robot[a[0]]
            closed += math.hypot(r[1] - a[1], r[2] - a[2]) <= band_hi
        still, walked = 0.0, True
    # the person's last stop, at the end of the run, is a pause too once it has lasted as
    # long as the shortest of the family's pauses (the robot has had as long to close in:
    # a follower that lost them on the last leg must not pass)
    from warmup_project.evaluate.families.person import FAST_PAUSE_S
    last = rec.person[-1] if rec.person else None
    if walked and still >= FAST_PAUSE_S[0] and last[0] in robot:
        pauses += 1
        r = robot[last[0]]
        closed += math.hypot(r[1] - last[1], r[2] - last[2]) <= band_hi
    return {'pauses': pauses, 'pauses_closed': closed}


def _judge_obstacles(scene, f, extra, runner, rec):
    why = _touch(f)
    if scene.extra.get('unreachable'):
        if extra.get('outcome') != UNREACHABLE:
            why.append('no way to the goal, but it ended %s' % extra.get('outcome'))
        else:
            after = [p for p in rec.path if p[0] >= rec.path[-1][0] - AFTER_DONE_S + 1e-6]
            moved = max(math.hypot(p[1] - after[0][1], p[2] - after[0][2]) for p in after)
            extra['moved_after_m'] = round(moved, 3)
            extra['reported_s'] = extra['ended_s']
            if moved > STILL_M:
                why.append('moved %.3f m after saying unreachable' % moved)
        return why
    if extra.get('outcome') == UNREACHABLE:
        why.append("said 'unreachable' where a way exists")
    elif extra.get('outcome') != DONE:      # aborted, or still going when the scene ended
        why.append('ended %s, not done' % extra.get('outcome'))
    final = f['final_goal_distance_m']
    if final is None or final > GOAL_M:
        why.append('ended %s m from the goal' % final)
    if f['min_clearance_m'] is not None and f['min_clearance_m'] < CLEARANCE_M:
        widest = widest_clearance_m(scene, runner.core.world)
        why.append('passed %.3f m from an obstacle%s' % (f['min_clearance_m'], '' if widest is None
                   else ' (its widest way leaves %.3f m)' % widest))
    shortest = scene.extra.get('shortest_path_m')
    if shortest and f['path_length_m']:
        extra['path_ratio'] = round(f['path_length_m'] / shortest, 3)
    return why


def widest_clearance_m(scene, world):
    """How much room the widest way from the start to an obstacle scene's goal leaves the
    body (evaluate/grid.py), or None: how near a robot has to pass in the tightest scenes,
    where the way is only just wider than CLEARANCE_M each side."""
    if 'goal_x' not in scene.params:
        return None
    start = tuple(world.robot_start)
    goal = to_parent(start, (scene.params['goal_x'], scene.params.get('goal_y', 0.0)))
    grid = FreeGrid(world.segments, world.obstacles, include=(start[:2], goal))
    widest = grid.widest_clearance_m(start[:2], goal)
    return None if widest is None else round(widest, 3)


def _square_param(scene, name):
    """The state machine's square's param (its 'square/' namespace)."""
    return _param(scene, DriveSquare, name, prefix='square/')


def _param(scene, controller, name, prefix=''):
    """A controller's param as the scene runs it: the scene's, else the default."""
    value = scene.params.get(prefix + name)
    if value is None:
        value = next(p.default for p in controller.PARAMS if p.name == name)
    return float(value)


def _driven_m(path, t0, t1):
    """The length of the robot's true path (rec.path) between t0 and t1."""
    xy = [(x, y) for t, x, y in path if t0 <= t <= t1]
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(xy, xy[1:]))


def _gap_m(path, t0, t1):
    """How far apart the robot's true positions (rec.path) at t0 and t1 are."""
    at = [min(path, key=lambda p: abs(p[0] - t)) for t in (t0, t1)]
    return math.hypot(at[1][1] - at[0][1], at[1][2] - at[0][2])


def _judge_fsm(scene, f, extra, runner, rec):
    """Every press while following starts a square that is driven (at least
    SQUARE_DRIVEN_SHARE of its perimeter, ending within SQUARE_CLOSED_M of where it began: a
    square given up, blocked, is not a cycle), and following again after it: within REFIND_S
    the follower's estimate is on the person (within TRACK_M; when the scene leaves it that
    long)."""
    states = [(t, m.data) for t, m in runner.io.published.get('fsm/state', [])]
    presses = [float(e['at_s']) for e in scene.events if e.get('press_bump')]
    perimeter_m = _square_param(scene, 'sides') * _square_param(scene, 'side_m')
    why, cycles = _touch(f), 0
    # every square ends in following again, whatever began it (a press, or a real bump):
    # a machine stuck in DRIVE_SQUARE would otherwise excuse every press that finds it there
    for i, (ts, name) in enumerate(states):
        following = i + 1 < len(states) and states[i + 1][1] == 'PERSON_FOLLOW'
        if name == 'DRIVE_SQUARE' and not following and \
                ts < scene.duration_s - SQUARE_MAX_S:
            why.append('the square begun at %.1f s never ended in PERSON_FOLLOW (then %s)'
                       % (ts, states[i + 1][1] if i + 1 < len(states) else 'nothing'))
    for t in presses:
        state_at = None
        for ts, name in states:
            if ts <= t:
                state_at = name
        if state_at == 'DRIVE_SQUARE':
            continue                      # pressed during a square: ignored by design
        if state_at != 'PERSON_FOLLOW':   # the machine ended (aborted), or never began
            why.append('press at %.1f s: the machine was %s' % (t, state_at or 'not running'))
            continue
        # what this press began: the very next states, the square at once (a later press's
        # square is not this one's)
        after = [(ts, name) for ts, name in states if ts > t]
        if [name for _, name in after[:2]] != ['DRIVE_SQUARE', 'PERSON_FOLLOW'] or \
                after[0][0] - t > PRESS_ANSWER_S:
            why.append('press at %.1f s: then %s' % (
                t, ' -> '.join('%s at %.1f s' % (name, ts) for ts, name in after[:2])
                or 'nothing'))
            continue
        driven = _driven_m(rec.path, after[0][0], after[1][0])
        if driven < SQUARE_DRIVEN_SHARE * perimeter_m:
            why.append('press at %.1f s: the square was given up after %.2f m of %.2f m'
                       % (t, driven, perimeter_m))
            continue
        gap = _gap_m(rec.path, after[0][0], after[1][0])
        if gap > SQUARE_CLOSED_M:
            why.append('press at %.1f s: the square ended %.2f m from where it began'
                       % (t, gap))
            continue
        found = _found_again(scene, rec, after[1][0], presses)
        if found is False:
            why.append('press at %.1f s: the person was not found again within %.0f s of '
                       'the square' % (t, REFIND_S))
            continue
        cycles += 1
    extra.update(cycles=cycles, transitions=len(states))
    return why


def _found_again(scene, rec, t_back, presses):
    """After a square (following again from t_back): did the follower's estimate come within
    TRACK_M of the person within REFIND_S? None when the scene gives it less time than that
    (it ends, or the next press comes)."""
    end = min([scene.duration_s] + [p for p in presses if p > t_back])
    if end - t_back < REFIND_S:
        return None
    person = {p[0]: p for p in rec.person}
    for e in rec.estimate:
        q = person.get(e[0])
        if q is not None and e[1] is not None and t_back <= e[0] <= t_back + REFIND_S and \
                math.hypot(e[1] - q[1], e[2] - q[2]) <= TRACK_M:
            return True
    return False


JUDGES = {'square': _judge_square, 'wall': _judge_wall, 'person': _judge_person,
          'obstacles': _judge_obstacles, 'fsm': _judge_fsm}
