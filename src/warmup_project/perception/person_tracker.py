"""The person tracker: leg candidates, judged by motion against the background, one gated track.

    tracker = PersonTracker()
    person = tracker.update(scan_xy, time_s, odom_pose)   # -> PersonEstimate or None

scan_xy is an (N, 2) array of points in base_link (neato.Scan.xy), time_s the scan's time,
odom_pose the robot's Pose2D in odom at that time (optional: without it the robot is taken
to stand still). The estimate is in base_link.

  1. candidates: perception.legs.detect (walls out, clusters, leg pairs, wide clusters, lone
     legs down to a single point);
  2. motion: every candidate's points are judged against a short odometry-registered memory
     of the scans before (perception.background): *static* when most of its points were
     there seconds ago and none was seen through, *moving* when some were seen through (the
     place was empty a moment ago). A wall end, a table or a chair is static; a walking
     person is moving, and a person who stops while tracked stays out of the memory;
  3. the track: an alpha-beta filter in odom, continued by the candidate nearest its
     prediction within gate_m (the gate grows with the time unseen at a person's walking
     speed, by GATE_GROWTH_MAX_M at most, and by LEG_GATE_M more after a lone leg; a lone leg
     counts LEG_ONLY_PENALTY_M further, a static candidate STATIC_PENALTY_M further). A track that
     has been matched to moving candidates MOVING_MATCHES times, or has moved MOVED_M in odom
     on candidates that were not static, is a *person*: from then on
     a static candidate does not continue it, and its points are kept out of the memory.
     A candidate within reach of another walker (perception.other_walkers: a passer-by seen
     moving about the track, followed loosely, who has walked a little) and nearer to them
     than to the track's prediction does not continue the track (the person unseen for a
     scan or two, the grown gate reached the leg of a passer-by stopped beside them), nor
     does a pair one of whose legs is so theirs (the person's near leg and a passer-by's
     pair up when they walk 0.2 to 0.5 m apart).
     Unmatched, it coasts on its prediction for coast_s, keeping its velocity COAST_HOLD_S,
     then fading it, and never further from where it was last seen than a walk
     (COAST_WALK_MPS for the time unseen); then it is lost (None). A person is kept longer,
     up to HIDDEN_COAST_S (scaled as coast_s is), while their prediction, within
     HIDDEN_REACH_M of where they were last seen, lies in the shadow of something nearer
     (most returns about the ray to it nearer by HIDDEN_NEARER_M):
     hidden, not gone, as when they walk past behind a passer-by standing in front of the
     robot (the robot stood still while they were confirmed anew). Time with no scan at all
     (a blind, frozen or refused laser: scans more than OUTAGE_GAP_S apart) is not counted
     in coast_s, up to OUTAGE_MAX_S of it;
  4. a new track: every candidate in the acquisition window that is not static and either
     well seen (strong) or moving starts a tentative track, the nearest to the robot first
     (up to MAX_TENTATIVE); so does, until the background can tell what stands still, a weak
     one in the window FIRST_CHOICE_MARGIN_M more in front than a tentative track seen well
     (the person standing in front as the robot starts, a point on each leg, lost to a bin
     seen well further off; with nothing seen well to weigh it against, a weak thing is more
     often a corner): it holds none back, is not the first track, and may take its place
     once ready (see FIRST_CHOICE_S below). One seen in confirm_scans scans, CONFIRM_STRONG
     of them strong or moving (or in STEADY_MATCHES, strong or not: a person close by, most
     of their beams missing, is seldom seen well), becomes the track: the one most in front
     (nearest, each radian of bearing counting FRONT_M_PER_RAD further), and none for up to
     HOLD_S while another more in front, seen well once, is not ready yet (the person
     standing in front, hidden by missing beams for a scan or two, was lost to a passer-by
     seen well). For FIRST_CHOICE_S after a track is confirmed with none before, while it
     has not shown itself a person, a tentative track in the window never matched to a
     moving candidate and more in front by FIRST_CHOICE_MARGIN_M takes its place once ready
     (the person standing in front was seen weakly, and was ready only after a chair seen
     well). While the track has not shown itself a person, tentative tracks are still
     followed, and once the track has been matched to static things STATIC_RUN times in a
     row (it is on furniture), they start all round the robot within the window's range (the
     robot faces the furniture, and the person beside or behind it walks off unseen), and a
     person confirmed among them takes its place (furniture loses to a person) if they are
     within the window's bearing at most GIVE_WAY_MARGIN_M less in front, and were first
     seen at most FROM_AFAR_M further from the front than the track is now (a person
     standing still in front is as still as furniture, and a passer-by further off, or one
     who walked in from further off or from the side, does not take their place), or else,
     within range, only once they have been ready and the track static for GIVE_WAY_HOLD_S
     (a passer-by walking past a person who stands still beside the robot is gone by then;
     and once that person walks, their track is no longer static, and is a person). Outside
     the window, only a tentative track that has moved MOVED_M is such a person: a dark
     chair beside the robot, seen in every other scan, looks moving in the memory, and does
     not move. A tentative track matched to a moving candidate or moved MOVED_M (a passer-by
     walking straight at the robot is seldom seen through), seen in confirm_scans scans and
     more than PAIR_MAX_M from the track claims the candidates nearer its prediction than
     the track's (within gate_m): the track does not take them (the person unseen for a
     scan, it took a passer-by followed as a tentative track). For REACQUIRE_S after a loss,
     candidates near where the person was last seen (REACQUIRE_M plus a REACQUIRE_WALK_MPS
     walk since, at most REACQUIRE_MAX_M) may start one outside the window too. An odometry
     jump or time going backwards drops the track. A static candidate continues a track only
     within gate_m of its prediction, however long the track has gone unseen and after a
     lone leg too: furniture does not walk;
  5. the estimate: the track's position, or, when it was matched to a lone leg and another
     lone leg, moving and claimed by no other walker, lies a long stride from that leg
     (PAIR_MAX_M to STRIDE_MAX_M), the track's position moved by half the way from its leg
     to the other: the person's centre, as near as the track is to its leg (the legs of a
     long stride are too far apart to pair, and the track keeps to one of them); predict()
     keeps that offset from the track until the next scan.

Known limit: a person standing still from before the robot first sees them is as still as
the furniture; they are taken by shape (a pair of legs), or in the first scans by being
more in front than what is seen well, until they move; seen weakly with nothing seen well
about, they are not taken until they move (a weak thing alone is more often a corner). A
walker who stays within the window's range of the robot for GIVE_WAY_HOLD_S meanwhile (out
of the window, once they have moved MOVED_M) takes their place, as they would a chair's. The
other way round, a person who walks in from afar, or from far to the side, past a chair the
track is on takes its place only after GIVE_WAY_HOLD_S, as a passer-by would a still
person's. And a passer-by hidden behind a still person for coast_s is seen anew as near as
they then are, and may take that person's place at once. A person who walks off behind a
wall's end or out of a door is hidden too: the track is held up to HIDDEN_COAST_S on a
coasting estimate within a walk of where they were last seen, and what comes out where
it is may continue it; one hidden longer (behind a cabinet 0.5 m wide 0.8 m off, walking
at 0.25 m/s 1.7 m away: about 4 s) is lost and confirmed anew.
"""
import math

import numpy as np

from warmup_project.geometry import rotate, to_local, to_parent, to_parent_array, wrap_angle
from warmup_project.perception.background import StaticBackground
from warmup_project.perception.other_walkers import OtherWalkers
from warmup_project.perception.legs import (COAST, CLUSTER_GAP_M, LEG, LEG_MAX_WIDTH_M,
                                            MAX_PERSON_SPEED_MPS, MIN_RANGE_M, PAIR, PAIR_MAX_M,
                                            WIDE, PersonEstimate, detect)
from warmup_project.perception.wall_runs import SENSOR_XY

GATE_M = 0.35                       # a candidate this close to the prediction continues the track
GATE_GROWTH_MPS = MAX_PERSON_SPEED_MPS  # the gate grows per second unseen as far as a person walks
GATE_GROWTH_MAX_M = 0.3             # ...up to this much (further, clutter in the gate is likelier
                                    # than the person: the recordings hold jumps to it)
COAST_S = 1.0                       # keep the track this long with no match, then lose it...
HIDDEN_COAST_S = 2.5                # ...or, a person, this long while where they would be
                                    # lies behind something nearer (hidden, not gone: walking
                                    # past behind a passer-by who stands in front of the robot)
HIDDEN_REACH_M = 0.4                # ...(while it is this near where they were last seen: a
                                    # track carried off on a ghost's speed is not hidden)
HIDDEN_HALF_WIDTH_M = 0.15          # ...most returns within this of the ray from the laser to
HIDDEN_NEARER_M = 0.3               # ...the prediction are this much nearer the laser than it
ODOM_JUMP_M = 0.5                   # the odometry moved this far between two scans: it was
ODOM_JUMP_RAD = 1.0                 # reset (or it jumped), and the track cannot be trusted
COAST_HOLD_S = 0.6                  # a track unseen this long keeps its velocity (missing beams
                                    # hide a walking person for a scan or two: fading at once
                                    # made the follower trail a walker by 6 cm)...
COAST_VELOCITY_TAU_S = 0.5          # ...then the velocity fades with this time constant
COAST_WALK_MPS = 0.5                # unseen, the estimate stays within this walk of where the
                                    # person was last seen: a person followed indoors walks
                                    # at about this (the robot follows at most 0.3 m/s), and a
                                    # velocity made of leg-to-leg hops must not carry it off
OUTAGE_GAP_S = 0.5                  # scans further apart than this: the laser was out (blind,
                                    # frozen, refused) for the rest of the gap, and time with no
                                    # scan at all does not count against a track: it coasts on...
OUTAGE_MAX_S = 4.0                  # ...but for this much outage at most: after a longer one
                                    # the person may be anywhere, and a new track must be
                                    # confirmed (near where they were last seen, or in front)
HOLD_S = 1.0                        # a tentative track ready to be the first track waits this long
                                    # at most for one more in front to be ready too...
FRONT_M_PER_RAD = 0.5               # ...more in front: nearer, counting each radian of bearing
                                    # off the heading as this much further
MAX_TENTATIVE = 5                   # tentative tracks kept while looking for a person
CONFIRM_SCANS = 3                   # scans a tentative track is seen in (each within coast_s
                                    # of the last) before it is reported...
CONFIRM_STRONG = 2                  # ...of which this many with a strong or moving match,
STEADY_MATCHES = 8                  # or seen in this many, strong or not (a person close by,
                                    # most of their beams missing, is seldom seen well)
ALPHA = 0.6                         # position gain of the alpha-beta filter
BETA = 0.15                         # velocity gain
LEG_ONLY_PENALTY_M = 0.10           # a lone leg counts as this much further than a person
STATIC_PENALTY_M = 0.30             # a static candidate counts as this much further
STATIC_SHARE = 0.5                  # a candidate is static when this share of its points is...
MOVING_SHARE = 0.25                 # ...and moving when this share was seen through
PERSON_RADIUS_M = 0.3              # a person's legs lie this near their centre (legs apart)
STRIDE_MAX_M = 0.65                 # two lone legs this far apart may be one long stride
LEG_GATE_M = PAIR_MAX_M / 2.0       # a track last seen on a lone leg: its gate grows by this
STATIC_RUN = 3                      # a track matched to static things this many times in a row
                                    # is on furniture, and gives way to a person
GIVE_WAY_MARGIN_M = 1.0             # ...to a person at once if at most this much less in front
FROM_AFAR_M = 0.5                   # and first seen at most this much further from the front
                                    # (_front_cost, range and bearing, from where the robot was
                                    # then) than the track is now: one who walked in from
                                    # further off, or from the side, is a passer-by; or to any
GIVE_WAY_HOLD_S = 3.0               # person within range, ready this long while the track stayed
                                    # on static things (a passer-by is gone by then; a chair
                                    # near the robot must not hold it from a person for good)
FIRST_CHOICE_S = 3.0                # for this long after a first track is confirmed, while it
                                    # has not moved, a still tentative track in the window more
FIRST_CHOICE_MARGIN_M = 0.3         # in front by this much that gets ready takes its place (the
                                    # person in front was seen too weakly, a chair well)
MOVING_MATCHES = 2                  # a track matched to moving candidates this often is a person
MOVED_M = 0.4                       # ...and so is one that has moved this far in odom matched to
                                    # things that were not background all along (a person walking
                                    # straight away is seldom seen through: the beams beside hit
                                    # where they were a moment before; furniture does not move)
REACQUIRE_M = 1.0                   # a lost person is looked for this near where last seen,
REACQUIRE_WALK_MPS = 0.3            # ...plus as far as they can have walked since (a walk),
REACQUIRE_MAX_M = 2.5               # ...at most this far...
REACQUIRE_S = 5.0                   # ...for this long after the loss, also outside the
                                    # acquisition window
ACQUIRE_BEARING_RAD = math.radians(60.0)   # a new track starts within this of the front...
ACQUIRE_RANGE_M = 2.5               # ...and this near


class _Track(object):
    """One track in odom: an alpha-beta filter on position and velocity."""

    def __init__(self, z, time_s, kind, strong, moving=False, first_cost=0.0):
        self.p = np.array(z, dtype=float)
        self.v = np.zeros(2)
        self.seen_p = self.p.copy()  # where it was last matched
        self.last_seen_s = time_s
        self.outage_s = 0.0         # of the time since last_seen_s, how long there was no scan
        self.matches = 1
        self.strong_matches = 1 if strong or moving else 0
        self.moving_matches = 1 if moving else 0
        self.kind = kind
        self.matched = None         # index of the candidate matched in the last scan
        self.static_run = 0         # its last matches in a row that were static (background)
        self.static_since_s = None  # when that run began
        self.anchor = self.p.copy()  # where its run of matches to non-background things began
        self.moved = False          # it has moved MOVED_M from there
        self.ready_s = None         # tentative: when it was first ready to be confirmed
        self.first_cost = first_cost  # how far from the robot's front it was first seen
                                    # (PersonTracker._front_cost; 0: at the front, for a
                                    # track built by hand)
        self.confirmed_s = None     # when it became the first track (after none)
        self.centre_offset = np.zeros(2)  # the person's centre from it, in the last scan
                                    # (PersonTracker._centre_offset: a long stride)

    @property
    def seen_well(self):
        """True once matched to a strong or moving candidate (every track but one started
        by PersonTracker._weak_in_front is, from its start)."""
        return self.strong_matches >= 1

    @property
    def person(self):
        """True once it has moved like a person (MOVING_MATCHES moving matches, or MOVED_M
        in odom on things that were not background)."""
        return self.moved or self.moving_matches >= MOVING_MATCHES

    def predicted(self, dt):
        return self.p + self.v * dt

    def correct(self, z, dt, alpha, beta):
        pred = self.predicted(dt)
        r = np.asarray(z, dtype=float) - pred
        self.p = pred + alpha * r
        if dt > 0.0:
            self.v = self.v + (beta / dt) * r
            speed = float(np.hypot(*self.v))
            if speed > MAX_PERSON_SPEED_MPS:
                self.v *= MAX_PERSON_SPEED_MPS / speed

    def looked_for_s(self, time_s):
        """How long the track has been looked for in scans and not found."""
        return time_s - self.last_seen_s - self.outage_s

    def coast(self, dt, unseen_s, since_seen_s):
        """Move on the prediction by dt; unseen_s: time looked for and not found, this step
        included. The velocity is kept for COAST_HOLD_S of that, then fades; the position
        stays within a COAST_WALK_MPS walk (for since_seen_s, outages included) of where it
        was last seen."""
        self.p = self.predicted(dt)
        away = self.p - self.seen_p
        reach = COAST_WALK_MPS * max(since_seen_s, 0.0)
        dist = float(np.hypot(*away))
        if dist > reach:
            self.p = self.seen_p + away * (reach / dist)
        fading_s = min(dt, unseen_s - COAST_HOLD_S)
        if fading_s > 0.0:
            self.v = self.v * math.exp(-fading_s / COAST_VELOCITY_TAU_S)


class PersonTracker(object):
    """Leg candidates judged by motion, walls out, one gated track that coasts briefly.

    update(scan_xy, time_s, odom_pose=None) -> PersonEstimate in base_link, or None before
    a track is confirmed and once it is lost. Give odom_pose always or never.
    predict(time_s, odom_pose) -> the person between scans (the track, moved by its last
    scan's centre_offset), seen from odom_pose.
    After update: .candidates (this scan's, base_link), .static and .moving (bool per
    candidate), .walls, .track_odom (x, y) or None (the track itself, on the leg it follows
    in a long stride, without centre_offset).
    """

    def __init__(self, gate_m=GATE_M, coast_s=COAST_S, confirm_scans=CONFIRM_SCANS,
                 acquire_bearing_rad=ACQUIRE_BEARING_RAD, acquire_range_m=ACQUIRE_RANGE_M,
                 min_range_m=MIN_RANGE_M, alpha=ALPHA, beta=BETA, cluster_gap_m=CLUSTER_GAP_M):
        self.gate_m, self.coast_s, self.confirm_scans = gate_m, coast_s, confirm_scans
        self.acquire_bearing_rad, self.acquire_range_m = acquire_bearing_rad, acquire_range_m
        self.min_range_m, self.alpha, self.beta = min_range_m, alpha, beta
        self.cluster_gap_m = cluster_gap_m
        self.background = StaticBackground()
        self.others = OtherWalkers()
        self.reset()

    def reset(self):
        """Forget the track, the tentative ones and the background."""
        self.track = None           # the confirmed _Track
        self.tentative = []         # _Tracks not confirmed yet
        self.lost = None            # (odom xy, time last seen, time lost) of the lost track
        self.last_time_s = None
        self.last_pose = None
        self.candidates = []
        self.scan_xy = np.zeros((0, 2))   # this scan's points (base_link), for _hidden
        self.static, self.moving = [], []
        self.judged = False         # the memory is old enough to tell background (see _judge)
        self.walls = []
        self.estimate = None
        self.background.reset()
        self.others.reset()

    def reset_track(self):
        self.track = None
        self.tentative = []
        self.lost = None
        self.others.reset()

    @property
    def track_odom(self):
        t = self.track
        return None if t is None else (float(t.p[0]), float(t.p[1]))

    def update(self, scan_xy, time_s, odom_pose=None):
        pose = tuple(odom_pose) if odom_pose is not None else (0.0, 0.0, 0.0)
        if self.last_time_s is not None and time_s < self.last_time_s:
            self.reset()            # time went backwards: a replay or a sim reset
        if self.last_pose is not None and (
                math.hypot(pose[0] - self.last_pose[0], pose[1] - self.last_pose[1]) > ODOM_JUMP_M
                or abs(wrap_angle(pose[2] - self.last_pose[2])) > ODOM_JUMP_RAD):
            self.reset_track()      # the odometry was reset or jumped: the track is lost
            self.background.reset()
        dt = 0.0 if self.last_time_s is None else time_s - self.last_time_s
        self.last_pose = pose
        self.last_time_s = time_s
        outage_s = max(0.0, dt - OUTAGE_GAP_S)
        for t in ([self.track] if self.track is not None else []) + self.tentative:
            t.outage_s += min(outage_s, max(0.0, OUTAGE_MAX_S - t.outage_s))
        cands, self.walls, _, xy = detect(scan_xy, self.cluster_gap_m)
        self.scan_xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        cands = [c for c in cands if math.hypot(c.x_m, c.y_m) >= self.min_range_m]
        self.candidates = cands
        self._judge(cands, pose, time_s)
        odom = [(c, np.array(to_parent(pose, (c.x_m, c.y_m))), s, m)
                for c, s, m in zip(cands, self.static, self.moving)]
        used = set()
        if self.track is not None:
            if not self._step(self.track, odom, time_s, dt, used, self._claimed(odom, dt)):
                self.lost = (self.track.seen_p.copy(), self.track.last_seen_s, time_s)
                self.track = None
        if self.track is None or not self.track.person:
            self._acquire(odom, pose, time_s, dt, used)
        else:
            self.tentative = []     # a person is tracked: nothing else is looked for
        self._remember(xy, pose, time_s)
        t = self.track
        self.others.update(time_s, [(z, moving) for _, z, _, moving in odom],
                           None if t is None else t.p, None if t is None else t.matched,
                           self._on_both_legs(odom))
        if self.track is None:
            self.estimate = None
            return None
        t.centre_offset = self._centre_offset(odom, used)
        self.estimate = self._local(t.p + t.centre_offset, pose, time_s)
        return self.estimate

    def _on_both_legs(self, cands):
        """True when the track took both of the person's legs in this scan: a pair, or a wide
        cluster wider than one leg can be (one up to LEG_MAX_WIDTH_M across is also a lone
        leg, and on one leg, the other may be a long stride off)."""
        t = self.track
        if t is None or t.matched is None:
            return False
        c = cands[t.matched][0]
        return c.kind == PAIR or (c.kind == WIDE and c.width_m > LEG_MAX_WIDTH_M)

    def _centre_offset(self, cands, used):
        """The person's centre from the track (odom): none, or, matched to a lone leg with
        another lone leg moving a long stride from it (PAIR_MAX_M to STRIDE_MAX_M), half the
        way from its leg to the other (the person's centre lies between their legs; the track
        keeps to the leg, with its filter's lag). Kept on the track until the next scan, for
        predict()."""
        t = self.track
        if t.matched is None or t.kind != LEG:
            return np.zeros(2)
        z = cands[t.matched][1]
        best = None
        for i, (c, other, static, moving) in enumerate(cands):
            if i == t.matched or i in used or c.kind != LEG or not moving or \
                    self.others.claims(other, self.last_time_s, float(np.hypot(*(other - t.p)))):
                continue
            apart = float(np.hypot(*(other - z)))
            if PAIR_MAX_M < apart <= STRIDE_MAX_M and (best is None or apart < best[0]):
                best = (apart, other)
        return np.zeros(2) if best is None else 0.5 * (best[1] - z)

    def predict(self, time_s, odom_pose=None):
        """The person between scans: the track's position predicted to time_s (no later than
        coast_s after the last scan), moved by its last scan's centre_offset (_centre_offset),
        in the base_link of odom_pose; None when there is no track."""
        if self.track is None or self.last_time_s is None:
            return None
        pose = odom_pose if odom_pose is not None else (0.0, 0.0, 0.0)
        ahead = min(max(0.0, time_s - self.last_time_s), self.coast_s)
        return self._local(self.track.predicted(ahead) + self.track.centre_offset, pose, time_s)

    # --- steps ------------------------------------------------------------------------

    def _judge(self, cands, pose, time_s):
        """self.static, self.moving: each candidate against the background memory."""
        self.static, self.moving = [], []
        aged = sum(1 for t in self.background.times
                   if t <= time_s - self.background.static_age_s)
        self.judged = aged >= self.background.static_min_scans
        if not cands:
            return
        pts = np.vstack([c.xy for c in cands])
        static, moving = self.background.evidence(time_s, to_parent_array(pose, pts))
        # each candidate's share of static and of moving points, all at once (every
        # candidate has a point at least: reduceat needs each slice to be non-empty)
        sizes = np.array([len(c.xy) for c in cands])
        starts = np.concatenate(([0], np.cumsum(sizes)[:-1]))
        static_share = (np.add.reduceat(static.astype(float), starts) / sizes).tolist()
        moving_share = (np.add.reduceat(moving.astype(float), starts) / sizes).tolist()
        for s, m in zip(static_share, moving_share):
            self.moving.append(m >= MOVING_SHARE)
            self.static.append(s >= STATIC_SHARE and m < MOVING_SHARE)

    def _remember(self, xy, pose, time_s):
        """Add this scan to the background, without the points of a person being tracked,
        seen in this scan or not (a person who stands still and goes unmatched for a scan
        or two must not turn into background from those scans: the track then refuses
        their legs as static, and loses them)."""
        pts = to_parent_array(pose, xy)
        exclude = None
        t = self.track
        if t is not None and t.person and len(pts):
            # where the track is, and where it was last seen (a coasting track moves on at
            # its velocity, past a person who stopped)
            exclude = (np.hypot(pts[:, 0] - t.p[0], pts[:, 1] - t.p[1]) <= PERSON_RADIUS_M) | \
                (np.hypot(pts[:, 0] - t.seen_p[0], pts[:, 1] - t.seen_p[1]) <= PERSON_RADIUS_M)
        self.background.add(time_s, to_parent(pose, SENSOR_XY), pts, exclude)

    def _claimed(self, cands, dt):
        """The candidates a tentative track claims from the track: within gate_m of the
        tentative's prediction and nearer to it than to the track's, for a tentative track
        matched to a moving candidate or moved (_Track.moved), seen in confirm_scans scans
        and more than PAIR_MAX_M from the track (a passer-by followed as a tentative track
        is not the person when the person goes unseen for a scan)."""
        if not self.tentative or self.track is None:
            return set()
        pred = self.track.predicted(dt)
        # a tentative track on the person's own other leg (a long stride) is no claimer
        claimers = [t.predicted(dt) for t in self.tentative
                    if (t.moving_matches >= 1 or t.moved) and t.matches >= self.confirm_scans]
        claimers = [q for q in claimers if float(np.hypot(*(q - pred))) > PAIR_MAX_M]
        claimed = set()
        for i, (c, z, static, moving) in enumerate(cands):
            mine = float(np.hypot(*(z - pred)))
            for q in claimers:
                theirs = float(np.hypot(*(z - q)))
                if theirs <= self.gate_m and theirs < mine:
                    claimed.add(i)
                    break
        return claimed

    def _step(self, track, cands, time_s, dt, used, claimed=()):
        """Match track to the cheapest candidate in its gate (and correct it), or coast it;
        candidates in claimed are not its to take. Returns False once it has gone unseen
        longer than coast_s (the track, a person hidden behind something nearer: the
        HIDDEN_COAST_S share of it)."""
        pred = track.predicted(dt)
        gate = self.gate_m + min(GATE_GROWTH_MPS * (time_s - track.last_seen_s), GATE_GROWTH_MAX_M)
        if track.kind == LEG:
            gate += LEG_GATE_M      # on one leg, the person's centre may be half a stride off
        best, best_cost = None, None
        for i, (c, z, static, moving) in enumerate(cands):
            if i in used or i in claimed or (static and track.person):
                continue
            d = float(np.hypot(*(z - pred)))
            # the gate grows for a person who walks on unseen, and by half a stride after a
            # lone leg; what stays put does not walk, and a still person's legs lie within
            # gate_m of their centre: a static candidate continues a track from within gate_m
            if d > (self.gate_m if static else gate):
                continue
            # another walker's: nearer to one of them than to the prediction, or a pair
            # with a leg of theirs (the person's leg paired with a passer-by's beside them)
            if track is self.track and (self.others.claims(z, time_s, d) or
                                        self._pair_across(c, pred, time_s)):
                continue
            cost = d + (LEG_ONLY_PENALTY_M if c.kind == LEG else 0.0) + \
                (STATIC_PENALTY_M if static else 0.0)
            if best_cost is None or cost < best_cost:
                best, best_cost = i, cost
        track.matched = best
        if best is None:
            unseen_s = track.looked_for_s(time_s)
            if unseen_s > self.coast_s and not (
                    track is self.track and track.person and
                    unseen_s <= self.coast_s * HIDDEN_COAST_S / COAST_S and
                    float(np.hypot(*(pred - track.seen_p))) <= HIDDEN_REACH_M and
                    self._hidden(pred)):
                return False
            track.coast(dt, track.looked_for_s(time_s), time_s - track.last_seen_s)
            track.kind = COAST
            return True
        c, z, static, moving = cands[best]
        track.correct(z, dt, self.alpha, self.beta)
        track.last_seen_s = time_s
        track.seen_p = track.p.copy()
        track.outage_s = 0.0
        track.kind = c.kind
        track.matches += 1
        track.strong_matches += 1 if c.strong or moving else 0
        track.moving_matches += 1 if moving else 0
        track.static_run = track.static_run + 1 if static else 0
        if track.static_run == 1:
            track.static_since_s = time_s
        elif not static:
            track.static_since_s = None
        if static or not self.judged:
            track.anchor = track.p.copy()   # background, or nothing to tell it from background
        elif float(np.hypot(*(track.p - track.anchor))) >= MOVED_M:
            track.moved = True
        used.add(best)
        return True

    def _hidden(self, pred):
        """True when pred (odom) lies in the shadow of something nearer in this scan: of
        the returns within HIDDEN_HALF_WIDTH_M of the ray from the laser to it, more lie
        HIDDEN_NEARER_M nearer the laser than it than not (these see through to it)."""
        x, y = to_local(self.last_pose, pred)
        x, y = x - SENSOR_XY[0], y - SENSOR_XY[1]
        r = math.hypot(x, y)
        if r <= HIDDEN_NEARER_M or not len(self.scan_xy):
            return False
        px, py = self.scan_xy[:, 0] - SENSOR_XY[0], self.scan_xy[:, 1] - SENSOR_XY[1]
        off = np.abs(wrap_angle(np.arctan2(py, px) - math.atan2(y, x)))
        near = np.hypot(px, py)[off < math.atan2(HIDDEN_HALF_WIDTH_M, r)] < r - HIDDEN_NEARER_M
        return 2 * int(np.count_nonzero(near)) > len(near)

    def _pair_across(self, c, pred, time_s):
        """True for a pair one of whose legs another walker claims (OtherWalkers.claims,
        against the leg's distance to pred, the track's prediction). The legs are in the
        base_link of self.last_pose, this scan's (update sets it before the steps)."""
        for leg in c.legs_xy:
            z = np.array(to_parent(self.last_pose, leg))
            if self.others.claims(z, time_s, float(np.hypot(*(z - pred)))):
                return True
        return False

    def _on_furniture(self):
        """True while the track has been matched to static things STATIC_RUN times in a row."""
        return self.track is not None and self.track.static_run >= STATIC_RUN

    def _startable(self, c, z, static, moving, pose, time_s):
        if static or not (c.strong or moving):
            return False
        near, ahead = self._window(math.hypot(c.x_m, c.y_m), math.atan2(c.y_m, c.x_m))
        if near and (ahead or self._on_furniture()):
            return True
        lost = self.lost
        return lost is not None and time_s - lost[2] <= REACQUIRE_S and \
            float(np.hypot(*(z - lost[0]))) <= min(
                REACQUIRE_MAX_M, REACQUIRE_M + REACQUIRE_WALK_MPS * (time_s - lost[1]))

    def _start(self, cands, order, pose, time_s, used, may_start):
        """Start a tentative track on each candidate (in that order) not in used that
        may_start(c, z, static, moving, pose, time_s) allows and that neither the track nor
        a tentative track has within gate_m, while there is room (MAX_TENTATIVE)."""
        for i in order:
            c, z, static, moving = cands[i]
            if i in used or len(self.tentative) >= MAX_TENTATIVE or \
                    not may_start(c, z, static, moving, pose, time_s):
                continue
            if self.track is not None and float(np.hypot(*(z - self.track.p))) <= self.gate_m:
                continue
            if any(float(np.hypot(*(z - t.p))) <= self.gate_m for t in self.tentative):
                continue
            self.tentative.append(_Track(z, time_s, c.kind, c.strong, moving,
                                         self._front_cost(z, pose)))
            used.add(i)

    def _weak_in_front(self, c, z, static, moving, pose, time_s):
        """True for a candidate seen weakly (neither strong nor moving, nor static) in the
        acquisition window, FIRST_CHOICE_MARGIN_M more in front (_front_cost) than a
        tentative track seen well: the person standing in front as the robot starts, their
        legs a point or two each (dark trousers miss the same beams scan after scan), lost to
        a bin or a chair seen well further off. _acquire asks it only while the background
        cannot tell what stands still. A track so started, while it is not seen_well, is
        ready once seen in STEADY_MATCHES scans, holds none back (HOLD_S: the person seen well
        after a square waited a second behind a weak thing in front), and is never the first
        track: it takes the first track's place as FIRST_CHOICE_S allows (_takes_over), once
        ready. With no tentative track seen well to weigh it against, none starts (a weak
        thing alone was a corner, followed for 1.4 s in a room with nobody in it:
        drive_square_2017)."""
        if static or moving or c.strong:
            return False
        if not all(self._window(math.hypot(c.x_m, c.y_m), math.atan2(c.y_m, c.x_m))):
            return False
        cost = self._front_cost(z, pose) + FIRST_CHOICE_MARGIN_M
        return any(t.seen_well and cost < self._front_cost(t.p, pose) for t in self.tentative)

    def _acquire(self, cands, pose, time_s, dt, used):
        """Carry the tentative tracks on; start one on each new candidate that may start one,
        nearest first (all round while the track is on furniture); confirm one seen in
        confirm_scans scans, CONFIRM_STRONG times strong or moving (or in STEADY_MATCHES): the
        one most in front (_front_cost). With no track (at the start, or after a loss), one
        that is ready waits up to HOLD_S for a tentative track more in front, seen well once,
        to be ready too (one that never is costs that second): the missing beams hide a person
        standing in front for a scan or two, and a passer-by seen well was taken for them.
        Before the background can tell what stands still, a weak candidate may start one too,
        after those (_weak_in_front). A ready one replaces the track as _takes_over says."""
        self.tentative = [t for t in self.tentative if self._step(t, cands, time_s, dt, used)]
        order = sorted(range(len(cands)), key=lambda i: math.hypot(cands[i][0].x_m,
                                                                   cands[i][0].y_m))
        self._start(cands, order, pose, time_s, used, self._startable)
        if not self.judged:
            # well seen first, then, more in front of the robot than those, the weakly seen
            self._start(cands, order, pose, time_s, used, self._weak_in_front)
        ready = [t for t in self.tentative if t.matches >= self.confirm_scans
                 and (t.strong_matches >= CONFIRM_STRONG or t.matches >= STEADY_MATCHES)]
        for t in ready:
            if t.ready_s is None:
                t.ready_s = time_s
        if self.track is None:
            # one never seen well (_weak_in_front) is not the first track, and holds none
            # back: it may take the first track's place once ready (_takes_over)
            ready = [t for t in ready if t.seen_well]
        if self.track is None and ready:
            front = min([t for t in self.tentative if t.seen_well],
                        key=lambda t: self._front_cost(t.p, pose))
            if front not in ready:
                ready = [t for t in ready if time_s - t.ready_s >= HOLD_S]
        if self.track is not None:
            ready = [t for t in ready if self._takes_over(t, pose, time_s)]
        if ready:
            first = self.track is None
            self.track = min(ready, key=lambda t: self._front_cost(t.p, pose))
            self.others.reset()     # placed about the old track: the new one may be among them
            if first:
                self.track.confirmed_s = time_s
            self.tentative = [t for t in self.tentative if t is not self.track]
            if self.track.person:
                self.tentative = []
            self.lost = None

    def _takes_over(self, t, pose, time_s):
        """True when the ready tentative track t takes the track's place:
          - the track is on furniture (_on_furniture) and t is a person: within the window's
            bearing and at most GIVE_WAY_MARGIN_M less in front, first seen at most
            FROM_AFAR_M further from the front than the track is now (a person standing
            still in front is as still as furniture, and a passer-by further off, or walking
            in from further off, is not taken for them), or else, within the window's range,
            once t has been ready and the track static for GIVE_WAY_HOLD_S (a passer-by
            beside a still person is gone by then), out of the window only once t has moved
            (a dark chair seen in every other scan looks moving, and stays put);
          - or the track was confirmed with none before (at the start, or after a loss) less
            than FIRST_CHOICE_S ago and has not shown itself a person, and t, never matched
            to a moving candidate, in the window, is FIRST_CHOICE_MARGIN_M more in front
            (the person in front was seen weakly and was ready only after a chair seen well).
        """
        track = self.track
        mine, theirs = self._front_cost(track.p, pose), self._front_cost(t.p, pose)
        near, ahead = self._window(*self._polar(t.p, pose))
        inside = ahead and near                 # in the window
        if self._on_furniture() and t.person:
            if ahead and theirs <= mine + GIVE_WAY_MARGIN_M and \
                    t.first_cost <= mine + FROM_AFAR_M:
                return True
            if (t.moved or inside) and near and \
                    time_s - max(t.ready_s, track.static_since_s) >= GIVE_WAY_HOLD_S:
                return True
        return track.confirmed_s is not None and not track.person and \
            time_s - track.confirmed_s <= FIRST_CHOICE_S and not t.person and \
            t.moving_matches == 0 and inside and theirs < mine - FIRST_CHOICE_MARGIN_M

    def _window(self, range_m, bearing_rad):
        """(near, ahead): within the acquisition window's range, and within its bearing."""
        return (range_m <= self.acquire_range_m,
                abs(wrap_angle(bearing_rad)) <= self.acquire_bearing_rad)

    @staticmethod
    def _polar(p_odom, pose):
        """(range, |bearing|) of a point in odom (a track's) from the robot at pose."""
        x, y = to_local(pose, p_odom)
        return math.hypot(x, y), abs(math.atan2(y, x))

    @staticmethod
    def _front_cost(p_odom, pose):
        """How far from the robot's front a point in odom (a track's) is: its range, plus
        FRONT_M_PER_RAD for each radian of bearing."""
        range_m, bearing_rad = PersonTracker._polar(p_odom, pose)
        return range_m + FRONT_M_PER_RAD * bearing_rad

    def _local(self, p_odom, pose, time_s):
        t = self.track
        local = to_local(pose, p_odom)
        vx, vy = rotate(-pose[2], t.v)
        unseen = max(0.0, time_s - t.last_seen_s)
        seen = t.last_seen_s == self.last_time_s
        return PersonEstimate(float(local[0]), float(local[1]), float(vx), float(vy), seen,
                              float(unseen), t.kind if seen else COAST)
