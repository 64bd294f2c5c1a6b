"""The person tracker scored against the hindsight references of ../shared/bags/labels.

Each labelled recording is read (tools.person_reference.read_run: /scan with the latest
accepted /odom, another robot's odometry filtered out), run through a fresh PersonTracker and
scored: right = a person reported within 0.3 m of the reference, wrong = one reported
further away, over the scans where the reference is known and the person is in front
(+-60 deg, 0.3 to 2.5 m). Issue 11's acceptance: right in >= 85 % and wrong in <= 5 % of the
scored scans of each, and >= 94 % on person_follow_2017-02-04 (the person alone 0.7 to 1.4 m
ahead). The references are hindsight, not ground truth (see labels/README.md). Skipped when
the recordings are absent (the bag_path fixture; WARMUP_BAGS overrides the folder).
"""
import os

import pytest

from warmup_project.perception.person import PersonTracker
from warmup_project.tools import person_reference as R

ACCEPT_RIGHT = 0.85            # issue 11: right in at least this share of the scored scans
ACCEPT_WRONG = 0.05            # ...and wrong in at most this share
ALONE_RIGHT = 0.94             # person_follow_2017-02-04 stays at least this good

# Not met yet on these two (see the report of the tracker's rewrite): strict, so that the
# day they pass the marker has to go.
NOT_MET = {
    'person_follow_bumps_2018-09-17': 'close person among furniture: right 94 %, wrong 6 % '
                                      '(3 of 50 scans)',
    'person_walk_static_robot_2017-01-30': 'person walking round the robot at 0.4 to 1 m: '
                                           'right 62 %, wrong 10 %',
}
# Floors below which a change is a regression (today's figures less about two scans' worth).
FLOOR = {
    'person_follow_2017-02-04': (0.97, 0.01),
    'person_follow_bumps_2018-09-17': (0.90, 0.10),
    'person_walk_static_robot_2017-01-30': (0.56, 0.15),
}


_SCORES = {}                   # bag path -> PersonScore, kept in memory for this run only


def _score(bag_path, name):
    bag = bag_path(name)
    labels = os.path.join(os.path.dirname(bag), 'labels', name + '.person.csv')
    if not os.path.isfile(labels):
        pytest.skip('reference %s not found' % labels)
    pytest.importorskip('rosbag')
    if bag not in _SCORES:
        frames = R.read_run(bag)
        _SCORES[bag] = R.score_run(R.run_tracker(frames, PersonTracker()),
                                   R.read_reference(labels))
    score = _SCORES[bag]
    assert score.scored > 0 and score.unmatched == 0
    return score


@pytest.mark.parametrize('name', [
    'person_follow_2017-02-04',
    pytest.param('person_follow_bumps_2018-09-17', marks=pytest.mark.xfail(
        strict=True, reason=NOT_MET['person_follow_bumps_2018-09-17'])),
    pytest.param('person_walk_static_robot_2017-01-30', marks=pytest.mark.xfail(
        strict=True, reason=NOT_MET['person_walk_static_robot_2017-01-30'])),
])
def test_tracker_meets_the_acceptance_on_the_labelled_recordings(bag_path, name):
    score = _score(bag_path, name)
    figures = R.format_score(score, name)
    assert score.right_share >= ACCEPT_RIGHT, figures
    assert score.wrong_share <= ACCEPT_WRONG, figures
    if name == 'person_follow_2017-02-04':
        assert score.right_share >= ALONE_RIGHT, figures


@pytest.mark.parametrize('name', sorted(FLOOR))
def test_tracker_is_no_worse_than_today_on_the_labelled_recordings(bag_path, name):
    score = _score(bag_path, name)
    right, wrong = FLOOR[name]
    figures = R.format_score(score, name)
    assert score.right_share >= right, figures
    assert score.wrong_share <= wrong, figures


@pytest.mark.parametrize('name', [
    'drive_square_2017',
    'wall_follow_left_2018',
    'wall_follow_right_2017',
])
def test_tracker_reports_no_person_in_recordings_with_nobody_there(bag_path, name):
    # a person follower started in a room with nobody in it must not drive off at a corner
    # or a chair leg: in these runs no person is about (the robot drives a square or follows
    # a wall; its scans show walls and furniture only), so any estimate is a false one
    pytest.importorskip('rosbag')
    frames = R.read_run(bag_path(name))
    reported = [round(t, 2) for t, est in R.run_tracker(frames, PersonTracker())
                if est is not None]
    assert frames and not reported, '%s: a person reported at t = %s s' % (name, reported[:10])
