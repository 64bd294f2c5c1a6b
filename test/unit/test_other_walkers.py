"""OtherWalkers: the walkers beside the person track, which the track must not take."""
import pytest

from warmup_project.perception import other_walkers as W
from warmup_project.perception.legs import PAIR_MAX_M

TRACK = (0.0, 0.0)
SCAN_S = 0.2
FAR_M = 10.0            # a track's prediction far off: only the walker's reach decides


def walk(walkers, points, moving=True, t0=0.0, track=TRACK):
    """Feed one candidate a scan along points (odom); returns the time after the last."""
    t = t0
    for xy in points:
        walkers.update(t, [(xy, moving)], track)
        t += SCAN_S
    return t


def test_a_walker_starts_only_on_a_moving_candidate_beyond_a_stride():
    walkers = W.OtherWalkers()
    walkers.update(0.0, [((1.0, 0.0), False)], TRACK)     # not seen moving
    walkers.update(0.0, [((0.6, 0.0), True)], TRACK)      # within a stride of the track
    assert len(walkers) == 0
    walkers.update(0.0, [((1.0, 0.0), True)], TRACK)
    assert len(walkers) == 1


def test_beside_a_track_on_both_legs_a_walker_starts_nearer():
    # 0.65 m off: a person's own other leg, seen alone in a long stride, may lie that far from
    # a track on one leg; not from one that took both legs (a pair) in this scan
    beside = (W.APART_WHOLE_M + 0.05, 0.0)
    assert W.APART_WHOLE_M < beside[0] < W.APART_M
    on_a_leg = W.OtherWalkers()
    on_a_leg.update(0.0, [(TRACK, False), (beside, True)], TRACK, matched=0, whole=False)
    assert len(on_a_leg) == 0
    untaken = W.OtherWalkers()      # whole, but the track took nothing in this scan
    untaken.update(0.0, [(beside, True)], TRACK, matched=None, whole=True)
    assert len(untaken) == 0
    on_both = W.OtherWalkers()
    on_both.update(0.0, [(TRACK, False), (beside, True)], TRACK, matched=0, whole=True)
    assert len(on_both) == 1


def test_a_walker_counts_once_it_has_moved():
    walkers = W.OtherWalkers()
    steps = [(1.5, 0.1 * k) for k in range(5)]           # 0.4 m in all
    t = walk(walkers, steps[:3])                          # 0.2 m: clutter may be misjudged
    assert not walkers.claims((1.5, 0.2), t, FAR_M)
    t = walk(walkers, steps[3:], t0=t)
    assert walkers.claims((1.5, 0.4), t, FAR_M)
    assert not walkers.claims((1.5, 0.4 + W.NEAR_M + 0.05), t - SCAN_S, FAR_M)


def test_a_walker_who_stops_and_turns_to_background_is_still_one():
    walkers = W.OtherWalkers()
    t = walk(walkers, [(1.5, 0.1 * k) for k in range(6)])
    t = walk(walkers, [(1.5, 0.5)] * 10, moving=False, t0=t)   # 2 s standing
    assert walkers.claims((1.5, 0.5), t, FAR_M)


def test_what_the_track_took_or_is_nearer_to_it_never_continues_a_walker():
    walkers = W.OtherWalkers()
    t = walk(walkers, [(1.5, 0.1 * k) for k in range(6)])     # last seen at (1.5, 0.5)
    walkers.update(t, [((1.5, 0.6), True)], TRACK, matched=0)
    # within PAIR_MAX_M of the track (0.3 m), and not half as near to the walker (0.2 m)
    walkers.update(t + SCAN_S, [((1.5, 0.7), True)], track_xy=(1.5, 1.0))
    # within the walker's reach (unseen 0.8 s) but nearer to the track than to the walker
    late = t + 3 * SCAN_S
    walkers.update(late, [((1.5, 1.12), True)], track_xy=(1.5, 1.7))
    assert len(walkers) == 1 and walkers.walkers[0].xy == (1.5, 0.5)
    assert walkers.claims((1.5, 0.5), late, FAR_M)


def test_a_passer_by_who_stopped_beside_the_persons_way_stays_theirs_as_the_track_passes():
    # they stopped 0.4 m from where the track then goes by for 2 s (longer than MEMORY_S):
    # still theirs (forgotten, they were taken for the person as they walked off:
    # person_distractor_025, seed 113)
    walkers = W.OtherWalkers()
    t = walk(walkers, [(1.5, 0.1 * k) for k in range(6)])     # last seen at (1.5, 0.5)
    stopped = (1.5, 0.5)
    for k in range(10):
        track = (1.1, 0.3 + 0.04 * k)                         # 0.4 to 0.45 m off
        walkers.update(t, [(stopped, False), (track, True)], track, matched=1)
        t += SCAN_S
    assert walkers.claims(stopped, t - SCAN_S, than_m=0.4)


def test_a_passer_by_seen_as_a_pair_and_two_legs_is_claimed_across_their_width():
    walkers = W.OtherWalkers()
    for k in range(6):
        y = 0.1 * k
        walkers.update(k * SCAN_S, [((1.5, y), True), ((1.35, y), True), ((1.65, y), True)],
                       TRACK)
    t = 5 * SCAN_S
    assert len(walkers) == 3
    assert walkers.claims((1.35 - W.NEAR_M + 0.02, 0.5), t, FAR_M)
    assert walkers.claims((1.65 + W.NEAR_M - 0.02, 0.5), t, FAR_M)


def test_a_walker_who_walks_back_where_they_came_from_still_counts():
    walkers = W.OtherWalkers()
    out = [(1.5, 0.1 * k) for k in range(5)]
    t = walk(walkers, out + out[::-1])
    assert walkers.walkers[0].xy == (1.5, 0.0) and walkers.claims((1.5, 0.0), t, FAR_M)


def test_a_walker_unseen_is_looked_for_further_then_forgotten():
    walkers = W.OtherWalkers()
    t = walk(walkers, [(1.5, 0.1 * k) for k in range(6)])     # last seen at t - SCAN_S
    beyond = (1.5, 0.5 + W.NEAR_M + 0.1)
    assert not walkers.claims(beyond, t - SCAN_S, FAR_M)
    assert walkers.claims(beyond, t - SCAN_S + 0.5, FAR_M)          # a walk of 0.25 m since
    walkers.update(t - SCAN_S + W.MEMORY_S + 0.1, [], TRACK)
    assert len(walkers) == 0


def test_claims_only_nearer_than_the_track_and_no_track_keeps_nothing():
    walkers = W.OtherWalkers()
    t = walk(walkers, [(1.5, 0.1 * k) for k in range(6)]) - SCAN_S
    point = (1.5, 0.6)                                        # 0.1 m from the walker
    assert walkers.claims(point, t, than_m=0.2)
    assert not walkers.claims(point, t, than_m=0.05)
    walkers.update(t, [(point, True)], None)
    assert len(walkers) == 0
