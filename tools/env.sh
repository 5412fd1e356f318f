#!/usr/bin/env bash
# Puts a shell (or one command) in cae_explore's environment:
#   source tools/env.sh          # in an interactive shell
#   tools/env.sh COMMAND ARGS    # run one command inside it
# The venv comes first on PATH (Debian's Python, which sees rospy), the catkin workspace is
# sourced, and ROS_HOME / ROS_LOG_DIR point inside the build tree.
_cae_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ ! -f "$_cae_repo/build/ws/devel/setup.bash" ]; then
  echo "cae_explore: not set up yet; run 'make setup' first" >&2
  return 1 2>/dev/null || exit 1
fi
export PYENV_VERSION=system
# catkin's setup scripts reference unset variables; source them without nounset.
_cae_nounset=$(set +o | grep nounset); set +u
# Sourced with no arguments: catkin's setup script reads its caller's ("--help" in
# "tools/env.sh cae-explore run --help" would go to its own option parser).
_cae_args=("$@"); set --
source "$_cae_repo/build/ws/devel/setup.bash"
set -- "${_cae_args[@]}"; unset _cae_args
eval "$_cae_nounset"
export PATH="$_cae_repo/.venv/bin:/usr/bin:$PATH"
export ROS_HOME="$_cae_repo/build/ros_home"
export ROS_LOG_DIR="$_cae_repo/build/ros_home/log"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
# ROS 1 has no authentication: a master or node listening on every interface lets anyone
# on the network publish cmd_vel. Simulations, the demo and the tests stay on loopback;
# on a robot, set ROS_IP (or ROS_HOSTNAME) to its interface before sourcing this.
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ]; then
  export ROS_IP=127.0.0.1
fi
mkdir -p "$ROS_LOG_DIR"
if [ "${BASH_SOURCE[0]}" = "$0" ] && [ $# -gt 0 ]; then
  exec "$@"
fi
