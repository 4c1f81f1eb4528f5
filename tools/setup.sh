#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for the workspace, idempotently:
#   1. Debian packages (ROS 1, PCL, pybind11, scikit-learn, ...), installed only when missing;
#   2. a virtual environment .venv made from /usr/bin/python3 with the system site packages,
#      for what Debian lacks (requirements.txt), refreshed only when that file changes;
#   3. the catkin workspace, built into build/ and devel/.
# A second run with everything present only checks and rebuilds what changed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

DEBIAN_PACKAGES=(
  build-essential cmake git
  ros-core-dev catkin python3-rospy python3-rostest python3-rosbag python3-roslaunch
  ros-message-generation ros-message-runtime
  ros-std-msgs libstd-msgs-dev python3-std-msgs
  libgeometry-msgs-dev python3-geometry-msgs libsensor-msgs-dev python3-sensor-msgs
  python3-nav-msgs python3-tf2-ros
  libpcl-dev pybind11-dev libgtest-dev
  python3-venv python3-pip python3-numpy python3-scipy python3-sklearn python3-matplotlib
  python3-tqdm python3-yaml python3-pytest
  python3-sqlalchemy python3-alembic python3-psycopg2 postgresql
)

log() { printf '[setup] %s\n' "$*"; }

missing=()
for pkg in "${DEBIAN_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if ((${#missing[@]})); then
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  log "Debian packages present"
fi

# The interpreter of every node, test and script: Debian's, which sees rospy.
PYTHON=/usr/bin/python3
VENV="$ROOT/.venv"
stamp="$VENV/.requirements.sha256"
want="$(sha256sum requirements.txt | cut -d' ' -f1)"
if [[ ! -x "$VENV/bin/python" ]]; then
  log "creating $VENV from $PYTHON"
  "$PYTHON" -m venv --system-site-packages "$VENV"
fi
if [[ "$(cat "$stamp" 2>/dev/null)" != "$want" ]]; then
  log "installing requirements.txt into $VENV"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r requirements.txt
  echo "$want" >"$stamp"
else
  log "virtual environment up to date"
fi

log "building the catkin workspace"
catkin_make --source "$ROOT" --directory "$ROOT" \
  -DPYTHON_EXECUTABLE="$VENV/bin/python" -DCATKIN_ENABLE_TESTING=ON \
  -DCMAKE_BUILD_TYPE=Release >"$ROOT/build.log" 2>&1 || {
  tail -n 40 "$ROOT/build.log"
  log "build failed; the full log is build.log"
  exit 1
}
log "workspace built (source devel/setup.bash to use it)"
