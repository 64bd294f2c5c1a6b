"""Scene generators, one module per behaviour, each with one or more families.

FAMILIES[behaviour][family] is a function (rng, index) -> Scene, where rng is a
random.Random seeded from (seed, index): the same seed gives the same scenes, file for
file, on any machine. Every generator proves its scene feasible (a free path on a grid, a
square that clears every obstacle) and draws again when it is not.
"""
from warmup_project.evaluate.families import fsm, obstacles, person, square, wall

FAMILIES = {
    'square': square.FAMILIES,
    'wall': wall.FAMILIES,
    'person': person.FAMILIES,
    'obstacles': obstacles.FAMILIES,
    'fsm': fsm.FAMILIES,
}
SEED_STRIDE = 100000        # scene i of seed S draws from random.Random(S * stride + i)


def generate(behaviour, family, seed, count):
    """The scenes [Scene] of one family, for a seed."""
    import random
    make = FAMILIES[behaviour][family]
    return [make(random.Random(seed * SEED_STRIDE + i), i) for i in range(count)]
