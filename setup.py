# Catkin runs this; do not run it by hand.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=['warmup_project', 'warmup_project.perception', 'warmup_project.control',
              'warmup_project.controllers', 'warmup_project.sim', 'warmup_project.tools',
              'warmup_project.evaluate', 'warmup_project.evaluate.families'],
    package_dir={'': 'src'},
))
