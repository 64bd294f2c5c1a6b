"""plot_run: draw a recorded run as a PNG: the path coloured by state, the square's corners,
the person's path, odometry beside ground truth.

    rosrun warmup_project plot_run RUN.bag OUT.png [--world NAME_OR_PATH]

Record a run with `rosbag record /sim/ground_truth /odom /sim/person /fsm/state` (fsm.launch
does it with record:=true). Reading and drawing are separate: read_run() returns plain
arrays, draw_run() takes them, so both are usable from tests and notebooks.
"""
import argparse
import sys

import numpy as np

from warmup_project.geometry import yaw_from_quaternion

STATE_COLORS = {'PERSON_FOLLOW': 'tab:blue', 'DRIVE_SQUARE': 'tab:orange'}
OTHER_STATE_COLOR = 'tab:gray'
CORNER_TURN_RATE_RADPS = 0.5     # a ground-truth yaw rate above this is a corner being turned
FIGURE_SIZE_IN = (8, 8)


class Run(object):
    """Plain arrays of one recorded run."""

    def __init__(self):
        self.truth = []      # (t, x, y, yaw, yaw_rate)
        self.odom = []       # (t, x, y)
        self.person = []     # (t, x, y)
        self.states = []     # (t, name)

    def finish(self):
        self.truth = np.array(self.truth, dtype=float).reshape(-1, 5)
        self.odom = np.array(self.odom, dtype=float).reshape(-1, 3)
        self.person = np.array(self.person, dtype=float).reshape(-1, 3)
        return self

    def state_at(self, t):
        name = None
        for ts, s in self.states:
            if ts > t:
                break
            name = s
        return name


def read_run(bag_path):
    import rosbag
    run = Run()
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, stamp in bag.read_messages(
                topics=['/sim/ground_truth', '/odom', '/sim/person', '/fsm/state']):
            t = stamp.to_sec()
            if topic == '/sim/ground_truth':
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                run.truth.append((t, p.x, p.y, yaw_from_quaternion(q.x, q.y, q.z, q.w),
                                  msg.twist.twist.angular.z))
            elif topic == '/odom':
                run.odom.append((t, msg.pose.pose.position.x, msg.pose.pose.position.y))
            elif topic == '/sim/person':
                run.person.append((t, msg.pose.position.x, msg.pose.position.y))
            elif topic == '/fsm/state':
                run.states.append((t, msg.data))
    return run.finish()


def square_corners(run):
    """Ground-truth positions where the robot turned on the spot during DRIVE_SQUARE."""
    corners = []
    turning = False
    for t, x, y, _, rate in run.truth:
        now = abs(rate) > CORNER_TURN_RATE_RADPS and run.state_at(t) == 'DRIVE_SQUARE'
        if now and not turning:
            corners.append((x, y))
        turning = now
    return np.array(corners).reshape(-1, 2)


def draw_run(run, out_path, world=None, title='warmup_project run'):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=FIGURE_SIZE_IN)
    if world is not None:
        for x1, y1, x2, y2 in world.segments:
            ax.plot([x1, x2], [y1, y2], color='black', linewidth=2)
        for x, y, r in world.obstacles:
            ax.add_patch(plt.Circle((x, y), r, color='dimgray'))
    if len(run.person):
        ax.plot(run.person[:, 1], run.person[:, 2], color='tab:green', linewidth=1,
                label='person (truth)')
    truth = run.truth
    if len(truth):
        labelled = set()
        names = [run.state_at(t) for t in truth[:, 0]]
        start = 0
        for i in range(1, len(truth) + 1):
            if i == len(truth) or names[i] != names[start]:
                name = names[start] or 'no state'
                label = name if name not in labelled else None
                labelled.add(name)
                ax.plot(truth[start:i + 1, 1], truth[start:i + 1, 2],
                        color=STATE_COLORS.get(name, OTHER_STATE_COLOR), linewidth=2.5,
                        label=label)
                start = i
        ax.plot(truth[0, 1], truth[0, 2], 'k^', markersize=10, label='start')
        corners = square_corners(run)
        if len(corners):
            ax.plot(corners[:, 0], corners[:, 1], 'rs', markersize=7, label='square corners')
    ax.set_aspect('equal')
    ax.set_xlabel('x in world (m)')
    ax.set_ylabel('y in world (m)')
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc='best', fontsize='small')
    fig.tight_layout()
    fig.savefig(out_path, dpi=100)
    plt.close(fig)
    return out_path


def main(argv=None):
    parser = argparse.ArgumentParser(description='Draw a recorded run as a PNG.')
    parser.add_argument('bag')
    parser.add_argument('out')
    parser.add_argument('--world', help='world name or YAML path, to draw the walls')
    args = parser.parse_args(argv)
    try:
        run = read_run(args.bag)
    except Exception as err:   # a missing or unreadable bag: say so, exit non-zero
        print('plot_run: cannot read %s: %s' % (args.bag, err), file=sys.stderr)
        return 1
    world = None
    if args.world:
        from warmup_project.world import load_world
        world = load_world(args.world)
    if not len(run.truth):
        print('plot_run: %s has no /sim/ground_truth messages' % args.bag, file=sys.stderr)
        return 1
    draw_run(run, args.out, world)
    states = [s for _, s in run.states]
    squares = sum(1 for s in states if s == 'DRIVE_SQUARE')
    print('plot_run: wrote %s (%.0f s, %d state changes, %d squares)'
          % (args.out, run.truth[-1, 0] - run.truth[0, 0], len(states), squares))
    return 0


if __name__ == '__main__':
    sys.exit(main())
