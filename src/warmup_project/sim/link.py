"""A late and lossy link, as the course's Wi-Fi between a Neato and the laptop is.

Each message sent at t arrives at t + delay_s, unless it is lost. Losses come in bursts
(a two-state Gilbert-Elliott channel): in the good state nothing is lost, in the bad state
everything is; the chance of going bad is chosen so that `loss` is the long-run share of
messages lost, and a bad spell lasts `burst` messages on average. Order is kept.

    link = Link(rng)
    link.set(delay_s=0.15, loss=0.1)
    link.send(now_s, item)     # queued, or lost
    link.due(now_s)            # [items] whose time has come, in the order sent
Pure: no rospy.
"""
import collections

DEFAULT_BURST = 3.0         # messages a bad spell lasts on average


def max_loss(burst=DEFAULT_BURST):
    """The largest long-run loss bursts of this length can give: even a link that goes bad
    after every good message loses burst of each burst + 1."""
    return burst / (burst + 1.0)


MAX_LOSS = max_loss()       # 0.75 with the default bursts


class LinkError(ValueError):
    """Delay or loss out of range."""


class Link(object):
    def __init__(self, rng, delay_s=0.0, loss=0.0, burst=DEFAULT_BURST):
        self.rng = rng
        self.queue = collections.deque()
        self.bad = False
        self.set(delay_s, loss, burst)

    def set(self, delay_s=0.0, loss=0.0, burst=DEFAULT_BURST):
        if not 0.0 <= delay_s < float('inf'):
            raise LinkError('link delay %r s: want a finite value >= 0' % (delay_s,))
        if not burst >= 1.0:
            raise LinkError('link burst %r: want at least 1 message' % (burst,))
        if not 0.0 <= loss <= max_loss(burst):
            raise LinkError('link loss %r: want a share in [0, %g] (bursts of %g messages)'
                            % (loss, max_loss(burst), burst))
        self.delay_s, self.loss, self.burst = float(delay_s), float(loss), float(burst)
        self.p_recover = 1.0 / self.burst
        # stationary share of the bad state = loss
        self.p_fail = (self.loss * self.p_recover / (1.0 - self.loss)) if self.loss else 0.0

    @property
    def perfect(self):
        return self.delay_s == 0.0 and self.loss == 0.0 and not self.queue

    def send(self, now_s, item):
        if self.loss > 0.0:
            self.bad = (self.rng.random() >= self.p_recover) if self.bad else \
                (self.rng.random() < self.p_fail)
            if self.bad:
                return False
        self.queue.append((now_s + self.delay_s, item))
        return True

    def due(self, now_s):
        out = []
        while self.queue and self.queue[0][0] <= now_s + 1e-9:
            out.append(self.queue.popleft()[1])
        return out
