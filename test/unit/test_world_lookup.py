"""Worlds by name come from the package's share directory as ROS finds it (rospkg through
ROS_PACKAGE_PATH: devel or install space), else from the source tree."""
import os

import pytest

from warmup_project import world

pytest.importorskip('rospkg')

PACKAGE_XML = """<?xml version="1.0"?>
<package format="3">
  <name>warmup_project</name>
  <version>0.1.0</version>
  <description>an installed copy</description>
  <maintainer email="dev@warmup.local">dev</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
"""


def installed_share(tmp_path):
    """tmp/share/warmup_project with one world, as `catkin_make install` lays it out."""
    share = tmp_path / 'share' / 'warmup_project'
    (share / 'worlds').mkdir(parents=True)
    (share / 'package.xml').write_text(PACKAGE_XML)
    (share / 'worlds' / 'only_installed.yaml').write_text(
        'robot: {x: 0.0, y: 0.0, yaw: 0.0}\nwalls: [[[1.0, -1.0], [1.0, 1.0]]]\n')
    return share


def test_the_share_directory_on_ros_package_path_is_used(tmp_path, monkeypatch):
    share = installed_share(tmp_path)
    monkeypatch.setenv('ROS_PACKAGE_PATH', str(tmp_path / 'share'))
    assert world.worlds_dir() == str(share / 'worlds')
    assert world.available_worlds() == ['only_installed']
    assert world.resolve_world_path('only_installed') == str(share / 'worlds' /
                                                             'only_installed.yaml')
    assert world.load_world('only_installed').name == 'only_installed'


def test_without_a_workspace_the_source_tree_is_used(monkeypatch):
    monkeypatch.delenv('ROS_PACKAGE_PATH', raising=False)
    assert world.worlds_dir() == world.WORLDS_DIR
    assert 'room' in world.available_worlds()


def test_a_workspace_without_the_package_falls_back_to_the_source_tree(tmp_path, monkeypatch):
    monkeypatch.setenv('ROS_PACKAGE_PATH', str(tmp_path))
    assert world.worlds_dir() == world.WORLDS_DIR


def test_a_path_is_taken_as_given(tmp_path, monkeypatch):
    installed_share(tmp_path)
    monkeypatch.setenv('ROS_PACKAGE_PATH', str(tmp_path / 'share'))
    path = os.path.join(world.WORLDS_DIR, 'room.yaml')
    assert world.resolve_world_path(path) == path
