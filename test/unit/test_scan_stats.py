"""scan_stats: the statistics tools/sim_vs_bags.py sets side by side, on scans whose answers
are known, and the report script itself on the real recordings (skipped without them)."""
import importlib.util
import math
import os

import numpy as np
import pytest

from warmup_project.neato import SCAN_ANGLE_MIN_RAD, SCAN_BEAMS, SCAN_INCREMENT_RAD
from warmup_project.tools import scan_stats as ss

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WALL_X_M = 1.0              # a flat wall x = 1 m in the laser frame
NOISE_SIGMA_M = 0.004


def wall_ranges(noise_m=0.0, rng=None, wall_x_m=WALL_X_M):
    """361 ranges of a laser facing a flat wall at x = wall_x_m (only the facing half hits)."""
    a = SCAN_ANGLE_MIN_RAD + SCAN_INCREMENT_RAD * np.arange(SCAN_BEAMS)
    with np.errstate(divide='ignore'):
        r = np.where(np.cos(a) > 0.5, wall_x_m / np.cos(a), 0.0)
    if noise_m:
        r = np.where(r > 0.0, r + rng.normal(0.0, noise_m, r.shape), 0.0)
    return r


def test_missing_mask_counts_zero_nan_inf_and_negative_as_missing():
    r = np.full(SCAN_BEAMS, 1.0)
    r[[0, 1, 2, 3]] = [0.0, np.nan, np.inf, -1.0]
    m = ss.missing_mask(r)
    assert m.shape == (ss.DISTINCT_BEAMS,)
    assert m[:4].all() and not m[4:].any()


def test_runs_are_taken_round_the_circle():
    flags = np.zeros(10, dtype=bool)
    flags[[0, 1, 8, 9]] = True          # one run of 4 across the seam
    flags[4] = True
    assert sorted(ss.circular_runs(flags)) == [1, 4]
    assert ss.circular_runs(np.ones(5, dtype=bool)) == [5]
    assert ss.circular_runs(np.zeros(5, dtype=bool)) == []


def test_run_summary_and_empty():
    s = ss.run_summary([1, 2, 3, 4, 100])
    assert s.median == 3 and s.longest == 100 and s.count == 5
    assert s.p90 == pytest.approx(np.percentile([1, 2, 3, 4, 100], 90))
    assert math.isnan(ss.run_summary([]).median)


def test_blind_scans_are_counted_and_left_out_of_the_runs():
    blind = np.zeros(SCAN_BEAMS)
    half = wall_ranges()
    miss, hit = ss.missing_and_hit_runs([blind, half])
    assert ss.blind_scans([blind, half]) == 1
    assert len(hit) == 1 and miss == [ss.DISTINCT_BEAMS - hit[0]]


def test_return_fraction_range_and_nearest():
    r = wall_ranges()
    frac = ss.return_fractions([r])[0]
    assert frac == pytest.approx(np.mean(r[:ss.DISTINCT_BEAMS] > 0.0))
    assert ss.nearest_returns([r])[0] == pytest.approx(WALL_X_M)
    assert ss.returned_ranges([r]).min() == pytest.approx(WALL_X_M)
    assert len(ss.nearest_returns([np.zeros(SCAN_BEAMS)])) == 0


def test_flat_wall_residual_is_zero_without_noise_and_near_sigma_with_it():
    assert max(ss.flat_wall_residuals_m(wall_ranges())) < 1e-9
    rng = np.random.default_rng(3)
    res = [x for _ in range(50) for x in ss.flat_wall_residuals_m(
        wall_ranges(NOISE_SIGMA_M, rng))]
    # near the wall's foot a range error is a perpendicular error; off it, cos(bearing) of it
    assert 0.6 * NOISE_SIGMA_M < np.median(res) < 1.1 * NOISE_SIGMA_M


def test_flat_wall_windows_skip_missing_beams():
    r = wall_ranges()
    r[::3] = 0.0                        # never 7 consecutive returns
    assert ss.flat_wall_residuals_m(r) == []


def test_static_noise_recovers_sigma_and_counts_stale_repeats():
    rng = np.random.default_rng(5)
    scans = [np.round(wall_ranges(NOISE_SIGMA_M, rng), 3) for _ in range(60)]
    fresh = ss.static_noise(scans)
    assert fresh.sigma_m == pytest.approx(NOISE_SIGMA_M, rel=0.15)
    assert fresh.stale_fraction < 0.15          # 1 mm rounding makes a few chance repeats
    repeated = [s for s in scans for _ in range(2)]  # every scan sent twice
    stale = ss.static_noise(repeated)
    assert stale.stale_fraction > 0.45
    assert stale.sigma_m == pytest.approx(NOISE_SIGMA_M, rel=0.15)


def test_static_noise_trims_a_moving_object():
    rng = np.random.default_rng(6)
    scans = [wall_ranges(NOISE_SIGMA_M, rng) for _ in range(40)]
    for s in scans[:10]:
        s[s > 0.0] -= 0.5               # something passes in front for a while
    assert ss.static_noise(scans).sigma_m < 1.5 * NOISE_SIGMA_M


def test_missing_persistence():
    r = wall_ranges()
    assert ss.missing_persistence([r, r, r]) == pytest.approx(1.0)
    shifted = np.roll(r, 90)
    p = ss.missing_persistence([r, shifted])
    assert 0.0 < p < 1.0
    assert math.isnan(ss.missing_persistence([r]))


def load_tool():
    path = os.path.join(ROOT, 'tools', 'sim_vs_bags.py')
    spec = importlib.util.spec_from_file_location('sim_vs_bags', path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_report_on_the_recordings(tmp_path):
    pytest.importorskip('rosbag', reason='the rosbag Python package is not installed')
    bags = os.environ.get('WARMUP_BAGS') or os.path.join(ROOT, '..', 'shared', 'bags')
    if not os.path.isdir(bags) or not any(f.endswith('.bag') for f in os.listdir(bags)):
        pytest.skip('no recordings at %s (set WARMUP_BAGS)' % os.path.abspath(bags))
    tool = load_tool()
    out = tmp_path / 'report.md'
    assert tool.main(['--bags', bags, '--out', str(out), '--scans', '40',
                      '--still-scans', '30']) == 0
    text = out.read_text()
    assert '| recordings, all |' in text and '| simulator, all |' in text
    for _, label, _, _, _ in tool.CHECKS:
        assert label in text


def test_report_without_recordings_exits_2(tmp_path, capsys):
    tool = load_tool()
    assert tool.main(['--bags', str(tmp_path), '--out', str(tmp_path / 'r.md')]) == 2
    assert 'no recordings' in capsys.readouterr().err
