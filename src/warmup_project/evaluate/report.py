"""What the evaluator writes: summary.json, summary.md and a picture of every failure.

Pure, apart from matplotlib for the pictures (imported only when one is drawn).
"""
import json
import math
import os

import numpy as np

Z95 = 1.959964          # the normal quantile of a two-sided 95 % interval
# figures whose median and p95 the summary shows, per behaviour (the scorer's, the family's)
FIGURES = {
    'square': ('closure_error_m', 'closure_heading_deg', 'square_time_s', 'touches'),
    'wall': ('wall_within_band_fraction', 'wall_distance_m', 'wall_heading_error_deg',
             'wall_distance_p95_m', 'touches', 'min_clearance_m'),
    'person': ('person_within_band_fraction', 'person_distance_m', 'person_losses',
               'min_person_distance_m', 'touches'),
    'obstacles': ('final_goal_distance_m', 'time_to_goal_s', 'path_length_m', 'path_ratio',
                  'min_clearance_m', 'touches', 'reported_s'),
    'fsm': ('cycles', 'transitions', 'touches'),
}


def wilson_interval(successes, n, z=Z95):
    """The Wilson score interval (low, high) of a success rate; (0, 1) for n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = successes / float(n)
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2.0 * n)) / denom
    half = z * math.sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def _value(result, key):
    v = result['figures'].get(key, result['extra'].get(key))
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def summarise(results, behaviour):
    """{(family, method): row} with n, successes, rate, interval, median/p95 of each figure."""
    groups = {}
    for r in results:
        groups.setdefault((r['family'], r['method']), []).append(r)
    rows = {}
    for key, group in sorted(groups.items()):
        ok = sum(1 for r in group if r['success'])
        lo, hi = wilson_interval(ok, len(group))
        figures = {}
        for name in FIGURES.get(behaviour, ()):
            values = [v for v in (_value(r, name) for r in group) if v is not None]
            if values:
                figures[name] = {'median': round(float(np.median(values)), 4),
                                 'p95': round(float(np.percentile(values, 95)), 4)}
        sim_s = sum(r['sim_s'] for r in group)
        wall_s = sum(r['wall_s'] for r in group)
        rows['%s/%s' % key] = {
            'family': key[0], 'method': key[1], 'n': len(group), 'successes': ok,
            'rate': round(ok / float(len(group)), 4), 'interval95': [round(lo, 4), round(hi, 4)],
            'figures': figures, 'real_time_factor': round(sim_s / wall_s, 1) if wall_s else None,
            'failures': sorted(r['name'] for r in group if not r['success'])}
    return rows


def write_summary(out_dir, behaviour, results, args_text):
    """summary.json and summary.md in out_dir; returns the markdown text."""
    rows = summarise(results, behaviour)
    slim = [{k: v for k, v in r.items() if k not in ('path', 'person', 'others')}
            for r in results]
    with open(os.path.join(out_dir, 'summary.json'), 'w') as f:
        json.dump({'behaviour': behaviour, 'command': args_text, 'rows': rows,
                   'results': sorted(slim, key=lambda r: (r['method'], r['name']))},
                  f, indent=1, sort_keys=True)
    text = markdown(behaviour, rows, results, args_text)
    with open(os.path.join(out_dir, 'summary.md'), 'w') as f:
        f.write(text)
    return text


def markdown(behaviour, rows, results, args_text):
    names = FIGURES.get(behaviour, ())
    lines = ['# %s: lockstep evaluation' % behaviour, '', '`%s`' % args_text, '',
             '| family | method | n | success | 95 %% interval | %s | x real time |' % ' | '.join(
                 '%s median (p95)' % n for n in names),
             '|---|---|---|---|---|%s---|' % ('---|' * len(names))]
    for row in rows.values():
        cells = []
        for n in names:
            f = row['figures'].get(n)
            cells.append('%g (%g)' % (f['median'], f['p95']) if f else '-')
        lines.append('| %s | %s | %d | %d (%.1f %%) | %.1f to %.1f %% | %s | %s |' % (
            row['family'], row['method'], row['n'], row['successes'], 100.0 * row['rate'],
            100.0 * row['interval95'][0], 100.0 * row['interval95'][1], ' | '.join(cells),
            row['real_time_factor']))
    failures = sorted((r for r in results if not r['success']),
                      key=lambda r: (r['method'], r['name']))
    lines += ['', '## Failures (%d)' % len(failures), '']
    if not failures:
        lines.append('None.')
    for r in failures:
        # a scene whose world could not be loaded has no picture (draw_failure needs it)
        picture = ', picture `failures/%s.png`' % _picture_name(r) if r['world'] else ''
        lines.append('- `%s` (%s, seed %d): %s; scene `%s`%s' % (
            r['name'], r['method'], r['seed'], '; '.join(r['why']), r['world'], picture))
    return '\n'.join(lines) + '\n'


def _picture_name(result):
    return '%s_%s' % (result['name'], result['method'])


def draw_failure(out_dir, result, world):
    """A PNG of the world, the robot's true path, the person's (and other walkers'), and
    the goal."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 6))
    for x1, y1, x2, y2 in world.segments:
        ax.plot([x1, x2], [y1, y2], color='0.3', lw=1.5)
    for x, y, r in world.obstacles:
        ax.add_patch(plt.Circle((x, y), r, color='orange'))
    path = np.array(result['path']).reshape(-1, 3)
    if len(path):
        sc = ax.scatter(path[:, 1], path[:, 2], c=path[:, 0], s=4, cmap='viridis',
                        label='robot (colour: time)')
        fig.colorbar(sc, ax=ax, label='time, s', shrink=0.7)
        ax.plot(path[0, 1], path[0, 2], 'bo', label='start')
    person = np.array(result['person']).reshape(-1, 3)
    if len(person):
        ax.plot(person[:, 1], person[:, 2], color='green', lw=1, label='person')
    others = result.get('others') or []
    for k in range(len(others[0][1]) if others else 0):
        xy = np.array([o[1][k] for o in others])
        ax.plot(xy[:, 0], xy[:, 1], color='magenta', lw=1, ls='--',
                label='another walker' if k == 0 else None)
    gx, gy = result['figures'].get('goal_x_m'), result['figures'].get('goal_y_m')
    if gx is not None:
        ax.plot(gx, gy, 'r*', ms=14, label='goal')
    ax.set_aspect('equal')
    ax.set_xlabel('x, m (world)')
    ax.set_ylabel('y, m (world)')
    ax.set_title('%s (%s, seed %d)\n%s' % (result['name'], result['method'], result['seed'],
                                           '; '.join(result['why'])), fontsize=8)
    ax.legend(fontsize=7, loc='best')
    folder = os.path.join(out_dir, 'failures')
    os.makedirs(folder, exist_ok=True)
    path_png = os.path.join(folder, _picture_name(result) + '.png')
    fig.savefig(path_png, dpi=80)
    plt.close(fig)
    return path_png
