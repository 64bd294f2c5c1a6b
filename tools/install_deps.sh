#!/usr/bin/env bash
# Installs what warmup_project needs on Debian 12 (bookworm): Debian's ROS 1
# (Noetic era) packages and smach from PyPI's standalone-smach, for
# /usr/bin/python3. Safe to run twice: it only installs what is missing.
set -euo pipefail

PY=/usr/bin/python3
APT_PACKAGES=(
  ros-core-dev catkin python3-catkin-pkg python3-rospy python3-rosbag python3-roslaunch
  python3-rostest python3-rosunit python3-rostopic python3-rosnode python3-rosservice
  python3-rosparam librostest-dev rosbash
  python3-tf2-ros python3-tf2-msgs python3-geometry-msgs python3-sensor-msgs
  python3-nav-msgs python3-std-msgs python3-std-srvs python3-visualization-msgs
  rviz
  python3-numpy python3-yaml python3-matplotlib python3-hypothesis python3-pytest python3-pip
  xvfb xauth imagemagick tmux make cmake g++
)

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "install_deps: apt-get not found; this script targets Debian 12. Missing: ${missing[*]}" >&2
    exit 1
  fi
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 || { echo "install_deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    SUDO=sudo
  fi
  echo "install_deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if ! "$PY" -c "import smach" >/dev/null 2>&1; then
  echo "install_deps: installing standalone-smach for $PY"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO "$PY" -m pip install --quiet --break-system-packages --no-warn-script-location standalone-smach==0.0.9
fi

"$PY" -c "import rospy, rosbag, tf2_ros, smach, numpy, yaml" || {
  echo "install_deps: dependencies installed but $PY cannot import them" >&2; exit 1; }
echo "install_deps: all dependencies present"
