"""Other walkers: the passers-by the person track did not take, followed loosely. Pure.

While a person is tracked, a passer-by's legs near them are the likeliest wrong match. The
person goes unseen for a scan or two (missing beams), the track's gate (grown for a person who
walks on unseen, and by half a stride after a lone leg) reaches one of the passer-by's legs,
and the track walks off with them. OtherWalkers keeps the walkers seen about the track, so
that the track does not take what is theirs: a candidate within a walker's reach and nearer
to them than to the track's prediction (person_tracker: PersonTracker._step):

  - a walker starts on each *moving* candidate (perception.background) no walker took,
    further than APART_M from the track: more than a stride (the person's own other leg is
    nearer), or than APART_WHOLE_M from a track that took both of the person's legs in this
    scan (a pair, or a cluster wider than one leg: no leg of theirs lies far from it). A
    passer-by seen well is so followed as three walkers, its pair and each leg: together
    they cover the passer-by's width;
  - the nearest candidate within its reach continues it: NEAR_M, plus a WALK_MPS walk for
    the time since it was last seen. Only one the track did not take, nearer to the walker
    than to the track, and, within PAIR_MAX_M of the track (where the person's legs lie
    about their centre), less than half as far from the walker as from the track
    (_theirs_below), so that a walker does not drift onto the person. Static or not: a
    passer-by who stops turns into background, and is still not the person; one who
    stopped beside the person stays theirs as the track comes near;
  - it is forgotten MEMORY_S after it was last seen;
  - it *counts* once it has walked WALKED_M from where it started. Clutter misjudged as
    moving (in the recordings, while the robot turns) stays where it is.

    walkers = OtherWalkers()
    walkers.claims(z, time_s, than_m)     # before the track takes candidate z (odom),
                                          # than_m its distance to the track's prediction
    walkers.update(time_s, candidates_odom, track_xy, matched, whole)   # after the track's
                                          # step; whole: it took both of the person's legs

Known limits: a walker on the leg of a passer-by who stands closer to the person than a
pair's width may, while that leg goes unseen, move onto the pair of their leg and the
person's, and then claim the person's leg (a reviewer's model of two people standing
0.15 m apart: the person's pair refused in 3 % of the scans; person_distractor_111, seed
131, where the simulator once let the person walk to 0.16 m of a waiting passer-by). The
walkers are forgotten when the track is lost or replaced (they were placed about a track
that may have been on the wrong thing), and MEMORY_S after they were last seen in scans,
so also during a laser outage. After either, a passer-by counts again only once seen
moving and walking WALKED_M.
"""
from warmup_project.geometry import distance
from warmup_project.perception.legs import PAIR_MAX_M

APART_M = 0.8           # a walker starts this far from the track at least (a stride spans up
                        # to 0.7 m: the person's other leg, seen alone, is nearer)
APART_WHOLE_M = 0.6     # ...or this far from a track on both of the person's legs: theirs lie
                        # within 0.3 m of it, and a passer-by's as near their centre (one who
                        # stopped 0.7 m beside the person, and walked off as the person went
                        # unseen for a scan, was taken for them)
NEAR_M = PAIR_MAX_M / 2.0   # from one scan to the next a walker's candidate moves from a leg
                        # to its pair's centre, or from leg to leg: up to half a pair's width
WALK_MPS = 0.5          # its reach grows this fast while unseen: a walk indoors (the tracker's
                        # COAST_WALK_MPS)
MEMORY_S = 1.0          # a walker unseen this long is forgotten (as long as the track coasts,
                        # the tracker's COAST_S)
WALKED_M = 0.3          # a walker counts once it has walked this far: more than a candidate's
                        # hop from leg to pair (NEAR_M), which clutter misjudged as moving makes


class _Walker(object):
    def __init__(self, xy, time_s):
        self.xy = xy
        self.start_xy = xy
        self.last_s = time_s
        self.counts = False

    def reach_m(self, time_s):
        return NEAR_M + WALK_MPS * max(0.0, time_s - self.last_s)

    def seen(self, xy, time_s):
        self.xy, self.last_s = xy, time_s
        self.counts = self.counts or distance(xy, self.start_xy) >= WALKED_M


class OtherWalkers(object):
    def __init__(self):
        self.reset()

    def reset(self):
        self.walkers = []

    def __len__(self):
        return len(self.walkers)

    def claims(self, xy, time_s, than_m):
        """True when the point xy (odom) at time_s is a walker's that counts: within its reach
        and nearer to it than than_m (the point's distance to the track's prediction)."""
        for w in self.walkers:
            if w.counts:
                d = distance(xy, w.xy)
                if d <= w.reach_m(time_s) and d < than_m:
                    return True
        return False

    def update(self, time_s, candidates, track_xy, matched=None, whole=False):
        """After the track's step: candidates [(xy odom, moving)], track_xy its position (None:
        no track, and nothing is kept), matched the index of the candidate it took (or None),
        whole: that candidate held both of the person's legs (a pair, or a cluster wider
        than one leg)."""
        if track_xy is None:
            self.reset()
            return
        walkers = [w for w in self.walkers if time_s - w.last_s <= MEMORY_S]
        points = [(float(xy[0]), float(xy[1])) for xy, _ in candidates]
        apart = [distance(xy, track_xy) for xy in points]
        free = set(i for i in range(len(candidates)) if i != matched)
        for w in walkers:
            reach = w.reach_m(time_s)
            near = [(distance(points[i], w.xy), i) for i in free]
            near = [(d, i) for d, i in near if d <= reach and d < _theirs_below(apart[i])]
            if near:
                _, i = min(near)
                free.discard(i)
                w.seen(candidates[i][0], time_s)
        apart_m = APART_WHOLE_M if whole and matched is not None else APART_M
        for i in sorted(free):
            xy, moving = candidates[i]
            if moving and apart[i] > apart_m:
                walkers.append(_Walker(xy, time_s))
        self.walkers = walkers


def _theirs_below(apart_m):
    """How near a walker a candidate apart_m from the track must lie to continue them:
    nearer than to the track and, within PAIR_MAX_M of it (where the person's own legs lie
    about their centre), less than half as far from the walker as from the track. Walkers
    were once kept off everything within PAIR_MAX_M, and a passer-by who had stopped beside
    the person's way was forgotten as the track came by, and taken for the person as they
    walked off (person_distractor_025, seed 113)."""
    return apart_m if apart_m > PAIR_MAX_M else 0.5 * apart_m
