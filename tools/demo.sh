#!/usr/bin/env bash
# make demo: the whole system on the default world (the cafeteria), headless and faster than
# real time, recorded; then the run's report. Writes runs/<timestamp>/: run.bag, map.pgm +
# map.yaml (the built map), trajectory.png, summary.json, launch.log; prints one result line.
#   DEMO_ARGS="world:=... goal:=[x,y] method:=gdae real_time_factor:=4" make demo
set -euo pipefail
cd "$(dirname "$0")/.."
out="runs/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
out=$(cd "$out" && pwd)
# A master of its own on a free port, so a running roscore or a test is not disturbed.
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
# The master alone (rosmaster, Python: on loopback with tools/env.sh's ROS_IP). roslaunch
# would add the C++ rosout, whose XML-RPC server listens on every interface.
tools/env.sh rosmaster --core -p "$port" > "$out/master.log" 2>&1 &
master=$!
trap 'kill $master 2>/dev/null || true' EXIT
# (not roslaunch --wait: with /use_sim_time set it waits on a clock nobody publishes yet)
tools/env.sh python -c 'import time, rosgraph
for _ in range(300):
    if rosgraph.Master("/demo").is_online(): break
    time.sleep(0.1)
else: raise SystemExit("cae_explore demo: the master did not start")' 
echo "cae_explore demo: exploring (roslaunch cae_explore explore.launch record:=true), log in $out/launch.log"
set +e
tools/env.sh roslaunch cae_explore explore.launch record:=true bag:="$out/run.bag" \
  real_time_factor:="${DEMO_RTF:-4.0}" ${DEMO_ARGS:-} > "$out/launch.log" 2>&1
status=$?
set -e
if [ ! -f "$out/run.bag" ]; then
  echo "cae_explore demo: no bag was written (roslaunch exit $status); see $out/launch.log" >&2
  tail -20 "$out/launch.log" >&2
  exit 1
fi
tools/env.sh python -m cae_explore report "$out/run.bag" --out "$out"
