#!/usr/bin/python3
"""rviz with the shipped config, under Xvfb, against the running demo.

Starts a virtual screen and rviz -d rviz/warmup.rviz, waits for it to draw, takes a
screenshot (kept as artifacts/rviz_screenshot.png) and checks that the laser scan (red
dots) and the markers (the world's walls, the state machine's text) are drawn, and that
rviz logged no errors or warnings about the config.
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

import numpy as np
import rospkg
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

SCREEN = '1280x900x24'


def rgb_of(name):
    """A markers.COLORS colour as 0-255 RGB, as rviz draws it unlit."""
    from warmup_project.markers import COLORS
    return tuple(int(round(255 * c)) for c in COLORS[name][:3])


DRAW_WALL_S = 25.0          # wall time rviz gets to start and draw
MIN_SCAN_PIXELS = 30        # red scan dots
MIN_WALL_PIXELS = 300       # the world's walls (MarkerArray on sim/world)
MIN_ROBOT_PIXELS = 50       # the robot's body marker
WALL_RGB, WALL_TOL = (153, 153, 153), 8
ROBOT_RGB, ROBOT_TOL = rgb_of('blue'), 30          # the simulator's robot body
PERSON_RGB, PERSON_TOL = rgb_of('green'), 30       # the follower's person estimate, the legs
TEXT_RGB, TEXT_TOL = rgb_of('white'), 20           # the state machine's state
MIN_PERSON_PIXELS = 30
MIN_TEXT_PIXELS = 30
VIEW_LEFT, VIEW_TOP, VIEW_BOTTOM = 0.3, 0.08, 0.85
LOG_PROBLEM = re.compile(r'\[ *(ERROR|WARN)\]')
# Debian's rviz asks rospack for a package it does not ship; not ours, not an rviz log line
KNOWN_NOISE = ('media_export', 'librospack')


def free_display():
    for n in range(90, 140):
        if not os.path.exists('/tmp/.X11-unix/X%d' % n) and not os.path.exists('/tmp/.X%d-lock' % n):
            return ':%d' % n
    raise AssertionError('no free X display number')


def read_png(path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.image as mpimg
    img = mpimg.imread(path)
    if img.dtype != np.uint8:
        img = (img[:, :, :3] * 255).astype(np.uint8)
    return img[:, :, :3].astype(int)


def render_view(img):
    """The 3-D view of the shipped layout: right of the displays panel, between the bars."""
    h, w = img.shape[:2]
    return img[int(VIEW_TOP * h):int(VIEW_BOTTOM * h), int(VIEW_LEFT * w):]


def colour_pixels(img, rgb, tol):
    return int(np.sum(np.all(np.abs(img - np.array(rgb)) <= tol, axis=2)))


def red_pixels(img):
    return int(np.sum((img[:, :, 0] > 180) & (img[:, :, 1] < 60) & (img[:, :, 2] < 60)))


class RvizTest(unittest.TestCase):
    def test_rviz_draws_scan_and_markers_without_errors(self):
        for tool in ('Xvfb', 'import', 'rviz'):
            self.assertIsNotNone(shutil.which(tool), '%s is not installed' % tool)
        simtest.wait_for_sim()
        pkg = rospkg.RosPack().get_path('warmup_project')
        artifacts = os.path.join(os.environ.get('ROS_HOME', '/tmp'), '..')
        out = os.path.abspath(os.path.join(artifacts, 'rviz_screenshot.png'))
        log_path = os.path.abspath(os.path.join(artifacts, 'rviz_test.log'))
        display = free_display()
        xvfb = subprocess.Popen(['Xvfb', display, '-screen', '0', SCREEN, '-nolisten', 'tcp'],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        env = dict(os.environ, DISPLAY=display)
        rviz = None
        try:
            time.sleep(1.0)
            with open(log_path, 'w') as log:
                rviz = subprocess.Popen(['rviz', '-d', os.path.join(pkg, 'rviz', 'warmup.rviz'),
                                         '__name:=rviz_test_view'],
                                        env=env, stdout=log, stderr=subprocess.STDOUT)
                time.sleep(DRAW_WALL_S)
                self.assertIsNone(rviz.poll(), 'rviz exited early; see %s' % log_path)
                subprocess.check_call(['import', '-display', display, '-window', 'root', out])
        finally:
            if rviz is not None and rviz.poll() is None:
                rviz.send_signal(signal.SIGINT)
                try:
                    rviz.wait(10)
                except subprocess.TimeoutExpired:
                    rviz.kill()
            xvfb.terminate()
            xvfb.wait(10)
        rospy.loginfo('rviz_test: screenshot %s' % out)
        img = render_view(read_png(out))
        scan = red_pixels(img)
        with open(log_path) as f:
            problems = [line.strip() for line in f
                        if LOG_PROBLEM.search(line) and not any(k in line for k in KNOWN_NOISE)]
        walls = colour_pixels(img, WALL_RGB, WALL_TOL)
        robot = colour_pixels(img, ROBOT_RGB, ROBOT_TOL)
        person = colour_pixels(img, PERSON_RGB, PERSON_TOL)
        label = colour_pixels(img, TEXT_RGB, TEXT_TOL)
        rospy.loginfo('rviz_test: %d scan, %d wall, %d robot, %d person, %d text pixels; '
                      '%d log problems' % (scan, walls, robot, person, label, len(problems)))
        self.assertGreaterEqual(scan, MIN_SCAN_PIXELS, 'no laser scan drawn in %s' % out)
        self.assertGreaterEqual(walls, MIN_WALL_PIXELS, 'no world markers drawn in %s' % out)
        self.assertGreaterEqual(robot, MIN_ROBOT_PIXELS, 'no robot marker drawn in %s' % out)
        self.assertGreaterEqual(person, MIN_PERSON_PIXELS, 'no person marker drawn in %s' % out)
        self.assertGreaterEqual(label, MIN_TEXT_PIXELS, 'no state text drawn in %s' % out)
        self.assertEqual(problems, [], 'rviz logged: %s' % problems[:5])


if __name__ == '__main__':
    rospy.init_node('rviz_test')
    rostest.rosrun('warmup_project', 'rviz_test', RvizTest)
