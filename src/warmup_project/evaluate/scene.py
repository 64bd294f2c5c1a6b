"""A scene: a world, the behaviour to run in it, and how to judge the run.

A scene is two YAML files side by side:
  NAME.yaml       the world, as the simulator reads it (`sim.launch world:=.../NAME.yaml`)
  NAME.task.yaml  behaviour, family, duration_s, params (the controller's ~params), sim
                  (neato_sim's own ~params the scene asks for, e.g. dropouts: surface),
                  score (score.ScoreConfig's fields: side_m, follow_m, distance_m, goal_x, ...),
                  events (a list of {at_s, press_bump: true}), extra (family figures, e.g.
                  the shortest free path, a distractor's path), feasible (why it is passable)
Pure: no rospy.
"""
import os

import yaml

from warmup_project.world import load_world, world_from_dict

BEHAVIOURS = ('square', 'wall', 'person', 'obstacles', 'fsm')
TASK_SUFFIX = '.task.yaml'
WORLD_SUFFIX = '.yaml'
DIGITS = 3                      # millimetres in the files


def rounded(value):
    """Floats rounded to the millimetre, through lists, tuples and dicts (for stable files)."""
    if isinstance(value, float):
        return round(value, DIGITS)
    if isinstance(value, (list, tuple)):
        return [rounded(v) for v in value]
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    return value


class Scene(object):
    def __init__(self, name, behaviour, family, world, duration_s, params=None, score=None,
                 events=(), extra=None, comment='', sim=None):
        if behaviour not in BEHAVIOURS:
            raise ValueError('behaviour %r: must be one of %s' % (behaviour, ', '.join(BEHAVIOURS)))
        self.name, self.behaviour, self.family = name, behaviour, family
        self.world_data = rounded(world)
        self.duration_s = float(duration_s)
        self.params = rounded(dict(params or {}))
        self.score = rounded(dict(score or {}))
        self.events = [rounded(dict(e)) for e in events]
        self.extra = rounded(dict(extra or {}))
        self.comment = comment
        self.sim = dict(sim or {})
        self.world_path = None

    def world(self):
        """The world_geometry.World (refused with a WorldError like any world file)."""
        if self.world_path is not None:
            return load_world(self.world_path)
        return world_from_dict(self.world_data, source='<scene %s>' % self.name, name=self.name)

    def task(self):
        return {'behaviour': self.behaviour, 'family': self.family, 'duration_s': self.duration_s,
                'params': self.params, 'score': self.score, 'events': self.events,
                'extra': self.extra, 'sim': self.sim}

    def write(self, folder):
        """Write NAME.yaml and NAME.task.yaml into folder; returns the world file's path."""
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, self.name + WORLD_SUFFIX)
        header = ''.join('# %s\n' % line for line in self.comment.splitlines())
        header += ('# Scene %s (%s / %s), written by the evaluator; its task: %s%s\n'
                   % (self.name, self.behaviour, self.family, self.name, TASK_SUFFIX))
        if self.sim:
            header += ('# It was run with neato_sim\'s %s: add them to sim.launch\n' % ' '.join(
                '%s:=%s' % kv for kv in sorted(self.sim.items())))
        _write_atomically(path, header + yaml.safe_dump(self.world_data, default_flow_style=None,
                                                        sort_keys=False))
        _write_atomically(os.path.join(folder, self.name + TASK_SUFFIX),
                          yaml.safe_dump(self.task(), default_flow_style=None, sort_keys=False))
        self.world_path = path
        return path


def _write_atomically(path, text):
    """Write text to path through a temporary file beside it and a rename: the evaluator's
    workers write the same scene once per method while another may be reading it, and a
    reader must see the whole file, never a truncated one."""
    tmp = '%s.%d.tmp' % (path, os.getpid())
    with open(tmp, 'w', newline='\n') as f:
        f.write(text)
    os.replace(tmp, path)


def load_scene(world_path):
    """A Scene from NAME.yaml and its NAME.task.yaml beside it."""
    base = world_path[:-len(WORLD_SUFFIX)] if world_path.endswith(WORLD_SUFFIX) else world_path
    task_path = base + TASK_SUFFIX
    with open(task_path) as f:
        task = yaml.safe_load(f)
    if not isinstance(task, dict):
        raise ValueError('%s: a task file must be a mapping' % task_path)
    with open(base + WORLD_SUFFIX) as f:
        world = yaml.safe_load(f)
    scene = Scene(os.path.basename(base), task['behaviour'], task.get('family', '?'), world,
                  task['duration_s'], task.get('params'), task.get('score'),
                  task.get('events', ()), task.get('extra'), sim=task.get('sim'))
    scene.world_path = base + WORLD_SUFFIX
    return scene
