"""bag_report's picture (report.png) of an Analysis: the map and the estimates against time.

    draw(analysis, 'report.png', title, summary_text)   # matplotlib (Agg), imported only then

The map (left) holds the occupancy grid (bag_report.Analysis.map: occupied dark, free white,
unknown grey, as obstacle_avoid's planner reads it), every PLOT_EVERY_N_SCANS-th scan's points
within PLOT_RANGE_M of the robot and those scans' wall fits by side, the person estimates
coloured by time and the robot's path, all in odom (in base_link, as seen from the robot, when
the bag has no odometry); on the right, the wall distance and person range above the valid beams, against
time, with the bump presses shaded; the summary text along the bottom. What is drawn is what
bag_report.Analysis collected: its map, points, wall_lines, path, people and rows.
"""
import math

import numpy as np

from warmup_project.geometry import to_parent_array
from warmup_project.perception.wall import LEFT, RIGHT

PLOT_EVERY_N_SCANS = 5          # the map draws every Nth scan
PLOT_RANGE_M = 3.0              # and only points this near the robot
WALL_COLOURS = {LEFT: 'tab:blue', RIGHT: 'tab:orange'}   # wall fits and distances by side
MAP_SHADES = {'occupied': 0.15, 'unknown': 0.85, 'free': 1.0}   # the grid's grey levels


def in_odom(pose, xy):
    """Points (N, 2) of base_link at pose, in odom (as given when pose is None)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return xy if pose is None else to_parent_array(pose, xy)


def draw(analysis, path, title, summary_text=''):
    """The report's picture: the map (left), distances and beams against time (right), and
    the summary text along the bottom."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(14, 7.5))
    grid = fig.add_gridspec(2, 2, width_ratios=(1.1, 1.0), height_ratios=(1.4, 1.0),
                            left=0.06, right=0.97, top=0.90, bottom=0.20, hspace=0.12,
                            wspace=0.30)
    draw_map(analysis, fig.add_subplot(grid[:, 0]), fig)
    dist = fig.add_subplot(grid[0, 1])
    beams = fig.add_subplot(grid[1, 1], sharex=dist)
    draw_time(analysis, dist, beams)
    fig.suptitle(title)
    if summary_text:
        fig.text(0.06, 0.02, summary_text, family='monospace', fontsize=9, va='bottom',
                 bbox=dict(boxstyle='round', facecolor='0.95', edgecolor='0.7'))
    fig.savefig(path, dpi=90)
    plt.close(fig)


def draw_map(analysis, ax, fig):
    """Scan points, wall fits and the person track in odom, with the robot's path; in
    base_link, as seen from the robot, when the bag has no odometry."""
    have_odom = bool(analysis.path)
    frame = 'odom' if have_odom else 'base_link'

    def usable(pose):
        return pose is not None or not have_odom
    grid = getattr(analysis, 'map', None)
    if have_odom and grid is not None:
        draw_grid(ax, grid)
    clouds = [in_odom(pose, xy) for _, pose, xy in analysis.points if usable(pose)]
    if clouds:
        xy = np.vstack(clouds)
        ax.plot(xy[:, 0], xy[:, 1], ',' if len(xy) > 20000 else '.', color='0.55',
                markersize=1.5, label='scan points (every %dth scan)' % PLOT_EVERY_N_SCANS)
    for side in (LEFT, RIGHT):
        lines = [in_odom(pose, (start, end)) for pose, s, start, end in analysis.wall_lines
                 if s == side and usable(pose)]
        for k, line in enumerate(lines):
            ax.plot(line[:, 0], line[:, 1], color=WALL_COLOURS[side], linewidth=1.2,
                    label='wall fit, %s side' % side if k == 0 else None)
        if lines:   # the side written on the middle fit too
            mid = lines[len(lines) // 2].mean(axis=0)
            ax.annotate('%s wall' % side, mid, color=WALL_COLOURS[side], fontsize=9,
                        fontweight='bold', xytext=(4, 4), textcoords='offset points',
                        bbox=dict(boxstyle='round,pad=0.1', facecolor='white', alpha=0.7,
                                  edgecolor='none'))
    if have_odom:
        robot = np.array([(p.x, p.y) for _, p in analysis.path])
        ax.plot(robot[:, 0], robot[:, 1], '-', color='k', linewidth=1.2, label='robot path')
        ax.plot(robot[0, 0], robot[0, 1], 'o', color='k', markersize=6, label='robot start')
        last = analysis.path[-1][1]
        ax.plot(last.x, last.y, marker=(3, 0, math.degrees(last.yaw) - 90), color='k',
                markersize=10, linestyle='none', label='robot end')
    else:
        ax.plot([0], [0], marker=(3, 0, -90), color='k', markersize=10, linestyle='none',
                label='robot (base_link)')
    people = [(t, in_odom(pose, xy)[0]) for t, pose, xy in analysis.people if usable(pose)]
    if people:
        t = np.array([p[0] for p in people])
        xy = np.array([p[1] for p in people])
        dots = ax.scatter(xy[:, 0], xy[:, 1], c=t, cmap='viridis', s=10, zorder=3,
                          label='person estimate (colour: time)')
        bar = fig.colorbar(dots, ax=ax, fraction=0.04, pad=0.02)
        bar.set_label('person estimate at t (s)')
    ax.set_aspect('equal', adjustable='datalim')
    if not have_odom:
        ax.set_xlim(-PLOT_RANGE_M, PLOT_RANGE_M)
        ax.set_ylim(-PLOT_RANGE_M, PLOT_RANGE_M)
    ax.set_xlabel('x in %s (m)' % frame)
    ax.set_ylabel('y in %s (m)' % frame)
    ax.set_title('map in %s: occupancy grid, points within %.0f m of the robot'
                 % (frame, PLOT_RANGE_M) if have_odom
                 else 'no /odom in the bag: seen from the robot (base_link)')
    ax.grid(True, alpha=0.3)
    # the map's key below the figure, beside the summary: on the map it would hide points
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc='lower right', bbox_to_anchor=(0.97, 0.01), ncol=3,
               fontsize='small', title='map')


def draw_grid(ax, grid):
    """A LocalGrid as a grey image in odom, cropped to the cells it has seen."""
    shade = np.full(grid.logodds.shape, MAP_SHADES['unknown'])
    shade[grid.free()] = MAP_SHADES['free']
    shade[grid.occupied()] = MAP_SHADES['occupied']
    seen = np.argwhere(grid.free() | grid.occupied())
    if not len(seen):
        return
    (i0, j0), (i1, j1) = seen.min(axis=0), seen.max(axis=0) + 1
    corner = (grid.origin_cell + (i0, j0)) * grid.resolution_m
    far = (grid.origin_cell + (i1, j1)) * grid.resolution_m
    ax.imshow(shade[i0:i1, j0:j1].T, origin='lower', cmap='gray', vmin=0.0, vmax=1.0,
              extent=(corner[0], far[0], corner[1], far[1]), interpolation='nearest', zorder=0)
    ax.plot([], [], 's', color=str(MAP_SHADES['occupied']), label='occupancy map: occupied')


def draw_time(analysis, dist, beams):
    """Distances (m) above, valid beams (count) below, against time; bump presses shaded."""
    rows = analysis.rows
    t = np.array([r['t'] for r in rows])

    def series(key):
        return np.array([r[key] if r[key] != '' else np.nan for r in rows], dtype=float)
    for side in (LEFT, RIGHT):
        d = np.array([r['wall_distance_m'] if r['wall_side'] == side else np.nan
                      for r in rows], dtype=float)
        if np.isfinite(d).any():
            dist.plot(t, d, '.', markersize=3, color=WALL_COLOURS[side],
                      label='wall distance, %s side' % side)
    rng = np.hypot(series('person_x_m'), series('person_y_m'))
    if np.isfinite(rng).any():
        dist.plot(t, rng, '.', markersize=3, color='tab:green', label='person range')
    dist.set_ylabel('distance (m)')
    dist.set_ylim(bottom=0.0)
    dist.set_title('estimates against time')
    beams.plot(t, [r['valid_beams'] for r in rows], color='0.4', linewidth=0.8,
               label='valid beams')
    beams.set_ylabel('valid beams (count)')
    beams.set_ylim(bottom=0)
    beams.set_xlabel('t since the start of the bag (s)')
    pressed = [r['bump'] for r in rows]
    for ax in (dist, beams):
        shade_presses(ax, t, pressed)
        ax.grid(True, alpha=0.3)
        handles, _ = ax.get_legend_handles_labels()
        if handles:
            ax.legend(loc='upper right', fontsize='small', framealpha=0.8)
    dist.tick_params(labelbottom=False)


def shade_presses(ax, t, pressed):
    """A red band over each stretch of scans with the bumper pressed."""
    k, first = 0, True
    while k < len(t):
        if not pressed[k]:
            k += 1
            continue
        j = k
        while j + 1 < len(t) and pressed[j + 1]:
            j += 1
        ax.axvspan(t[k], t[j] if j > k else t[k] + 0.1, color='tab:red', alpha=0.25,
                   label='bumper pressed' if first else None)
        first, k = False, j + 1
