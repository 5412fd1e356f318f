#!/usr/bin/env bash
# Sets up everything cae_explore needs, from nothing, idempotently:
#   1. Debian's ROS packages (tools/apt-packages.txt),
#   2. .venv: /usr/bin/python3 venv over the system site-packages, with requirements.txt,
#   3. .venv38: Python 3.8 venv with the robot-side runtime only (requirements-runtime.txt),
#   4. build/ws: a catkin workspace holding this package, built with catkin_make so that the
#      message classes come from genpy.
# Each step is skipped when its stamp matches the inputs that produced it.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
mkdir -p build/stamps
say() { printf '[setup] %s\n' "$*"; }
stamp_ok() { [ -f "build/stamps/$1" ] && [ "$(cat "build/stamps/$1")" = "$2" ]; }
stamp_set() { printf '%s' "$2" > "build/stamps/$1"; }

# 1. Debian packages
pkgs=$(grep -v -E '^\s*(#|$)' tools/apt-packages.txt | tr '\n' ' ')
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
if [ -n "$missing" ]; then
  say "installing Debian packages:$missing"
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends $missing
else
  say "Debian packages present"
fi

# 2. The main venv (ROS + torch + analysis), on Debian's Python so that rospy is importable.
key=$(cat requirements.txt | sha1sum | cut -d' ' -f1)
if ! stamp_ok venv "$key" || [ ! -x .venv/bin/python ]; then
  say "creating .venv"
  [ -x .venv/bin/python ] || /usr/bin/python3 -m venv --system-site-packages .venv
  .venv/bin/python -m pip install -q --upgrade pip
  OMP_NUM_THREADS=1 .venv/bin/python -m pip install -q -r requirements.txt
  stamp_set venv "$key"
else
  say ".venv up to date"
fi

# 3. Python 3.8 venv with only the runtime packages (ROS Noetic's own Python).
py38=${PY38:-/root/.pyenv/versions/3.8.18/bin/python3.8}
key=$(cat requirements-runtime.txt | sha1sum | cut -d' ' -f1)
if [ -x "$py38" ]; then
  if ! stamp_ok venv38 "$key" || [ ! -x .venv38/bin/python ]; then
    say "creating .venv38"
    [ -x .venv38/bin/python ] || "$py38" -m venv .venv38
    .venv38/bin/python -m pip install -q -r requirements-runtime.txt
    stamp_set venv38 "$key"
  else
    say ".venv38 up to date"
  fi
else
  say "no Python 3.8 at $py38 (set PY38): the Python 3.8 checks will be skipped"
fi

# 4. The catkin workspace. The package directory there links to each top-level entry of
# the repo, so edits need no copy; linking the repo itself would make a cycle (the
# workspace lives inside it) that roslaunch's resource search would follow forever.
ws=build/ws
pkg="$ws/src/cae_explore"
[ -L "$pkg" ] && rm "$pkg"
mkdir -p "$pkg"
for entry in "$repo"/* "$repo"/.ci; do
  name=$(basename "$entry")
  case "$name" in build|runs) continue ;; esac
  [ -e "$entry" ] && ln -sfn "$entry" "$pkg/$name"
done
for link in "$pkg"/*; do [ -e "$link" ] || rm -f "$link"; done  # entries since removed
key=$(cat package.xml CMakeLists.txt setup.py msg/*.msg | sha1sum | cut -d' ' -f1)
if ! stamp_ok catkin "$key" || [ ! -f "$ws/devel/setup.bash" ]; then
  say "building the catkin workspace $ws"
  (cd "$ws" && PATH=/usr/bin:$PATH catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 \
     -DCATKIN_ENABLE_TESTING=ON > "$repo/build/catkin_make.log" 2>&1) \
     || { tail -40 build/catkin_make.log; say "catkin_make failed: see build/catkin_make.log"; exit 1; }
  stamp_set catkin "$key"
else
  say "catkin workspace up to date"
fi
say "done"
