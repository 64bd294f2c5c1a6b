"""One builder for every Marker the behaviours, the simulator and the state machine draw.

Callers pass plain data (points as (x, y) pairs, a frame name, a colour from
COLORS); this module alone knows visualization_msgs' boilerplate.
"""
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

# name -> (r, g, b, a)
COLORS = {
    'red': (1.0, 0.1, 0.1, 1.0),
    'green': (0.1, 0.9, 0.1, 1.0),
    'blue': (0.2, 0.4, 1.0, 1.0),
    'yellow': (1.0, 0.9, 0.1, 1.0),
    'magenta': (1.0, 0.1, 1.0, 1.0),
    'cyan': (0.1, 0.9, 0.9, 1.0),
    'orange': (1.0, 0.55, 0.0, 1.0),
    'white': (1.0, 1.0, 1.0, 1.0),
    'grey': (0.6, 0.6, 0.6, 1.0),
    'translucent': (0.3, 0.6, 1.0, 0.25),
}
LINE_WIDTH_M = 0.03
POINT_SIZE_M = 0.08
TEXT_HEIGHT_M = 0.25
ARROW_SHAFT_M = 0.04


def _color(name):
    r, g, b, a = COLORS[name]
    return ColorRGBA(r, g, b, a)


def _base(ns, marker_id, frame, kind, color, stamp=None):
    m = Marker()
    m.header.frame_id = frame
    if stamp is not None:
        m.header.stamp = stamp
    m.ns, m.id, m.type, m.action = ns, marker_id, kind, Marker.ADD
    m.pose.orientation.w = 1.0
    m.color = _color(color)
    return m


def _points(xys, z=0.0):
    return [Point(float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else z) for p in xys]


def sphere(ns, marker_id, frame, xy, color='green', diameter_m=0.15, stamp=None):
    """A ball at xy, e.g. a target or a person estimate."""
    m = _base(ns, marker_id, frame, Marker.SPHERE, color, stamp)
    m.pose.position.x, m.pose.position.y = float(xy[0]), float(xy[1])
    m.scale.x = m.scale.y = m.scale.z = diameter_m
    return m


def points(ns, marker_id, frame, xys, color='yellow', size_m=POINT_SIZE_M, stamp=None):
    """A cloud of square dots."""
    m = _base(ns, marker_id, frame, Marker.POINTS, color, stamp)
    m.scale.x = m.scale.y = size_m
    m.points = _points(xys)
    return m


def line_strip(ns, marker_id, frame, xys, color='cyan', width_m=LINE_WIDTH_M, stamp=None,
               closed=False):
    """A polyline through xys (closed back to the first point if asked)."""
    m = _base(ns, marker_id, frame, Marker.LINE_STRIP, color, stamp)
    m.scale.x = width_m
    pts = list(xys) + ([xys[0]] if closed and len(xys) else [])
    m.points = _points(pts)
    return m


def line_list(ns, marker_id, frame, segments, color='grey', width_m=LINE_WIDTH_M, stamp=None,
              z=0.0):
    """Separate segments, each ((x1, y1), (x2, y2))."""
    m = _base(ns, marker_id, frame, Marker.LINE_LIST, color, stamp)
    m.scale.x = width_m
    m.points = _points([p for seg in segments for p in seg], z)
    return m


def arrow(ns, marker_id, frame, start_xy, vector_xy, color='red', stamp=None):
    """An arrow from start along vector (both in frame)."""
    m = _base(ns, marker_id, frame, Marker.ARROW, color, stamp)
    m.scale.x, m.scale.y, m.scale.z = ARROW_SHAFT_M, 2 * ARROW_SHAFT_M, 2 * ARROW_SHAFT_M
    end = (start_xy[0] + vector_xy[0], start_xy[1] + vector_xy[1])
    m.points = _points([start_xy, end])
    return m


def cylinder(ns, marker_id, frame, xy, radius_m, height_m=0.3, color='grey', stamp=None):
    """An upright cylinder standing on the floor (obstacles, legs)."""
    m = _base(ns, marker_id, frame, Marker.CYLINDER, color, stamp)
    m.pose.position.x, m.pose.position.y = float(xy[0]), float(xy[1])
    m.pose.position.z = height_m / 2.0
    m.scale.x = m.scale.y = 2.0 * radius_m
    m.scale.z = height_m
    return m


def text(ns, marker_id, frame, xy, label, color='white', height_m=TEXT_HEIGHT_M, z_m=0.6,
         stamp=None, frame_locked=False):
    """Text floating at xy, z_m above the floor; frame_locked: rviz moves it with its frame
    (a label above the robot in base_link)."""
    m = _base(ns, marker_id, frame, Marker.TEXT_VIEW_FACING, color, stamp)
    m.frame_locked = frame_locked
    m.pose.position.x, m.pose.position.y, m.pose.position.z = float(xy[0]), float(xy[1]), z_m
    m.scale.z = height_m
    m.text = str(label)
    return m


def delete(ns, marker_id, frame):
    """Remove one marker."""
    m = _base(ns, marker_id, frame, Marker.ARROW, 'white')
    m.action = Marker.DELETE
    return m


def array(markers):
    """A MarkerArray of the given markers."""
    out = MarkerArray()
    out.markers = list(markers)
    return out
