"""Packaging: every node script installed by name, catkin_lint -W2 clean, and
tools/install_deps.sh's apt list made from package.xml's keys."""
import os
import re
import shutil
import stat
import subprocess
import xml.etree.ElementTree as ET

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def read(name):
    with open(os.path.join(ROOT, name)) as f:
        return f.read()


def package_parts():
    """The parts of the checkout that make the package (the Makefile's PACKAGE_PARTS)."""
    m = re.search(r'^PACKAGE_PARTS\s*:=\s*(.+)$', read('Makefile'), re.M)
    assert m, 'the Makefile has no PACKAGE_PARTS line'
    return m.group(1).split()


def installed_programs():
    """The files catkin_install_python(PROGRAMS ...) of CMakeLists.txt names."""
    m = re.search(r'catkin_install_python\(\s*PROGRAMS(.*?)DESTINATION', read('CMakeLists.txt'),
                  re.S)
    assert m, 'CMakeLists.txt has no catkin_install_python(PROGRAMS ... DESTINATION ...)'
    return set(m.group(1).split())


def test_every_node_script_is_installed_by_name():
    scripts = set()
    for name in os.listdir(os.path.join(ROOT, 'scripts')):
        path = os.path.join(ROOT, 'scripts', name)
        if os.path.isfile(path) and os.stat(path).st_mode & stat.S_IXUSR:
            scripts.add('scripts/' + name)
    listed = installed_programs()
    assert not scripts - listed, 'add to catkin_install_python(PROGRAMS ...) in ' \
        'CMakeLists.txt: %s' % sorted(scripts - listed)
    assert not listed - scripts, 'listed, not an executable script: %s' % sorted(listed - scripts)


def copy_package(dest):
    """A copy of the package as it is shipped (no ws/, no caches) in dest/warmup_project:
    catkin_lint checks a folder named as the package, and would count a built ws/ in."""
    pkg = os.path.join(str(dest), 'warmup_project')
    os.makedirs(pkg)
    ignore = shutil.ignore_patterns('__pycache__', '*.pyc', '.pytest_cache')
    for part in package_parts():
        src = os.path.join(ROOT, part)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(pkg, part), ignore=ignore, symlinks=True)
        else:
            shutil.copy2(src, os.path.join(pkg, part))
    return pkg


@pytest.mark.skipif(shutil.which('catkin_lint') is None,
                    reason='catkin_lint not installed (Debian package catkin-lint; '
                           'tools/install_deps.sh installs it)')
def test_catkin_lint_finds_no_problem(tmp_path):
    pkg = copy_package(tmp_path)
    run = subprocess.run(['catkin_lint', '-W2', '--color', 'never', pkg],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, timeout=120, cwd=str(tmp_path))
    assert run.returncode == 0, run.stdout
    assert 'found 0 problems' in run.stdout, run.stdout


def package_keys():
    keys = set()
    for element in ET.parse(os.path.join(ROOT, 'package.xml')).getroot():
        if element.tag.endswith('depend') and element.text:
            keys.add(element.text.strip())
    return keys


def apt_list():
    run = subprocess.run(['bash', os.path.join(ROOT, 'tools', 'install_deps.sh'), '--list'],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         universal_newlines=True, timeout=60)
    assert run.returncode == 0, run.stderr
    return run.stdout.split()


def test_install_deps_takes_its_list_from_package_xml():
    packages = set(apt_list())
    keys = package_keys()
    assert {'rospy', 'tf', 'rosgraph_msgs', 'rospkg', 'python3-numpy'} <= keys
    for key, deb in [('rospy', 'python3-rospy'), ('tf', 'python3-tf'),
                     ('tf2_ros', 'python3-tf2-ros'), ('rosgraph_msgs', 'python3-rosgraph-msgs'),
                     ('python3-numpy', 'python3-numpy'), ('catkin', 'catkin'), ('rviz', 'rviz')]:
        assert key in keys and deb in packages, (key, deb)
    assert 'smach' in keys and not any('smach' in p for p in packages)   # PyPI's, not apt's
    assert 'catkin-lint' in packages


@pytest.mark.skipif(shutil.which('dpkg-query') is None or shutil.which('apt-cache') is None,
                    reason='not a Debian system (no dpkg-query / apt-cache)')
def test_every_apt_package_is_installed_or_known_to_apt():
    unknown = []
    for deb in apt_list():
        installed = subprocess.run(['dpkg-query', '-W', '-f=${Status}', deb],
                                   stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                   universal_newlines=True).stdout
        if 'install ok installed' in installed:
            continue
        policy = subprocess.run(['apt-cache', 'policy', deb], stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, universal_newlines=True).stdout
        if not re.search(r'Candidate: [^(\s]', policy):
            unknown.append(deb)
    assert not unknown, 'Debian has no package %s: see debian_name in tools/install_deps.sh' \
        % unknown


def test_every_python_package_is_in_setup_py():
    """catkin_python_setup() installs only the packages setup.py names: one left out is
    missing from the install space (its scripts fail there with ModuleNotFoundError)."""
    src = os.path.join(ROOT, 'src')
    found = set()
    for dirpath, dirnames, filenames in os.walk(os.path.join(src, 'warmup_project')):
        dirnames[:] = [d for d in dirnames if d != '__pycache__']
        if '__init__.py' in filenames:
            found.add(os.path.relpath(dirpath, src).replace(os.sep, '.'))
    listed = set(re.findall(r"'(warmup_project(?:\.\w+)*)'", read('setup.py')))
    assert not found - listed, 'add to packages=[...] in setup.py: %s' % sorted(found - listed)
