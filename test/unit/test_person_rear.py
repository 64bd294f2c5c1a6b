"""The person follower backs off from a person too close only into space it has seen free.

test/data/worlds/person_post_behind.yaml: the person stands 0.45 m ahead, a post 0.15 m behind
the robot's back. The laser misses most beams (the simulator's Neato dropouts), so the latest
scan alone often held nothing behind, and the follower reversed at full speed into the post.
"""
import os

import pytest

from warmup_project.controllers.person_follow import PersonFollow
from warmup_project.evaluate.lockstep import Lockstep, quiet_ros_logging
from warmup_project.world import load_world

quiet_ros_logging()
WORLD = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data', 'worlds',
                     'person_post_behind.yaml')
RUN_S = 20.0


@pytest.mark.parametrize('seed', range(8))
def test_backing_off_from_a_close_person_never_reaches_the_post_behind(seed):
    world = load_world(WORLD)
    runner = Lockstep(world, {'seed': seed}, duration_s=RUN_S)
    post_x = float(world.obstacles[0][0])
    gaps = []       # the robot's back to the post's surface (m)
    runner.probes.append(lambda r: gaps.append(
        r.core.robot.pose.x - r.core.robot.radius_m - (post_x + float(world.obstacles[0][2]))))
    runner.run(PersonFollow(io=runner.io).run)
    figures = runner.scorer.figures()
    assert figures['touches'] == 0, figures
    assert min(gaps) > 0.02, 'came within %.3f m of the post' % min(gaps)
