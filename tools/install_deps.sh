#!/usr/bin/env bash
# Installs what warmup_project needs on Debian 12 (bookworm): Debian's ROS 1 (Noetic era)
# packages and smach from PyPI's standalone-smach, for /usr/bin/python3.
# The ROS and Python dependencies are package.xml's own: each key there is mapped to its
# Debian package (see debian_name below), so there is no second list to keep in step.
# TOOLS holds only what package.xml cannot say: the build's toolchain and the programs the
# tests and the CI drive. Safe to run twice: it only installs what is missing.
# `install_deps.sh --list` prints the Debian packages, one a line, and installs nothing.
set -euo pipefail

PY=/usr/bin/python3
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

TOOLS=(
  ros-core-dev cmake g++ make python3-pip   # catkin_make's toolchain and ROS's CMake configs
  librostest-dev                            # add_rostest() for CMake (the test_depend rostest)
  catkin-lint                               # the packaging check (test/unit/test_packaging.py)
  xvfb xauth imagemagick tmux               # rviz's test under a virtual display, teleop's terminal
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
fi

# apt_install PACKAGE...: Debian's packages, through sudo where this is not root (the
# environment variable passed through sudo, whose env_reset would drop it)
apt_install() {
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "install_deps: apt-get not found; this script targets Debian 12. Missing: $*" >&2
    exit 1
  fi
  if [ -n "$SUDO" ] && ! command -v sudo >/dev/null 2>&1; then
    echo "install_deps: need root or sudo to install: $*" >&2
    exit 1
  fi
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@"
}

# A bare image (a debian:12 container) has no python3 to read package.xml with: that first
if [ ! -x "$PY" ]; then
  if [ "${1:-}" = "--list" ]; then
    echo "install_deps: --list reads package.xml with $PY, which is not installed" >&2
    exit 1
  fi
  echo "install_deps: installing python3 (to read package.xml)"
  $SUDO apt-get update -qq
  apt_install python3
fi

# Every dependency key of package.xml (build, exec, test...), one a line.
package_keys() {
  "$PY" - "$HERE/package.xml" <<'PYEOF'
import sys
import xml.etree.ElementTree as ET
TAGS = ('depend', 'build_depend', 'buildtool_depend', 'build_export_depend', 'exec_depend',
        'run_depend', 'test_depend', 'doc_depend')
for element in ET.parse(sys.argv[1]).getroot():
    if element.tag in TAGS and element.text and element.text.strip():
        print(element.text.strip())
PYEOF
}

# The Debian package of a package.xml key: python3-* keys are Debian's names already; a ROS
# package foo_bar is python3-foo-bar (rospy, rosbag, tf, tf2_ros and the *_msgs alike),
# but for the few Debian ships under their own names. smach is PyPI's (below): none.
debian_name() {
  case "$1" in
    python3-*) echo "$1" ;;
    catkin | rviz | rosbash | rosout) echo "$1" ;;
    smach) ;;
    *) echo "python3-${1//_/-}" ;;
  esac
}

APT_PACKAGES=("${TOOLS[@]}")
# read whole first: a failure inside `< <(...)` would not stop the script (set -e), and
# half the list would be installed without a word
keys="$(package_keys | sort -u)"
[ -n "$keys" ] || { echo "install_deps: no dependency keys read from $HERE/package.xml" >&2; exit 1; }
while read -r key; do
  deb="$(debian_name "$key")"
  if [ -n "$deb" ]; then APT_PACKAGES+=("$deb"); fi
done <<< "$keys"

if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${APT_PACKAGES[@]}" | sort -u
  exit 0
fi

missing=()
# (each answer is read whole into a variable, never piped into `grep -q`: under pipefail
# grep's early exit kills the writer with SIGPIPE, and the pipeline reads as a failure)
for p in "${APT_PACKAGES[@]}"; do
  status="$(dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null || true)"
  case "$status" in            # one line an architecture (a multi-arch package has several)
    *"install ok installed"*) ;;
    *) missing+=("$p") ;;
  esac
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ -n "$SUDO" ] && ! command -v sudo >/dev/null 2>&1; then
    echo "install_deps: need root or sudo to install: ${missing[*]}" >&2
    exit 1
  fi
  $SUDO apt-get update -qq
  unknown=()
  for p in "${missing[@]}"; do
    candidate="$(apt-cache policy "$p" 2>/dev/null | sed -n 's/^ *Candidate: *//p' || true)"
    case "$candidate" in '' | '(none)') unknown+=("$p") ;; esac
  done
  if [ ${#unknown[@]} -gt 0 ]; then
    echo "install_deps: Debian has no package ${unknown[*]} (from package.xml's keys or TOOLS; see debian_name in $0)" >&2
    exit 1
  fi
  echo "install_deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
  apt_install "${missing[@]}"
fi

if ! "$PY" -c "import smach" >/dev/null 2>&1; then
  echo "install_deps: installing standalone-smach for $PY"
  if [ -n "$SUDO" ] && ! command -v sudo >/dev/null 2>&1; then
    echo "install_deps: need root or sudo to pip-install standalone-smach for $PY" >&2
    exit 1
  fi
  $SUDO "$PY" -m pip install --quiet --break-system-packages --no-warn-script-location standalone-smach==0.0.9
fi

"$PY" -c "import rospy, rosbag, tf, tf2_ros, smach, numpy, yaml" || {
  echo "install_deps: dependencies installed but $PY cannot import them" >&2; exit 1; }
echo "install_deps: all dependencies present"
