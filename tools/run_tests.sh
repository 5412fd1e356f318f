#!/usr/bin/env bash
# Runs cae_explore's checks. With no argument: all of them, in this order:
#   lint   ruff check over the whole tree (settings in pyproject.toml)
#   unit   pytest suite on the main venv (Python 3.11, Debian's ROS visible), the
#          catkin install-space test (test/install) included
#   py38   the tests of what a robot runs, on Python 3.8 with only the runtime packages
#          (requirements-runtime.txt): every subject but learning/ (torch, gymnasium),
#          analysis/test_bags.py (rosbags), property/ (hypothesis) and install/
#   ros    every rostest file, through catkin_make run_tests in the build/ws workspace
# Exits non-zero if any check fails. Expects `tools/setup.sh` to have run (make test does).
set -uo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
cd "$repo"
what=${1:-all}
status=0
say() { printf '\n[test] %s\n' "$*"; }

if [ "$what" = all ] || [ "$what" = lint ]; then
  say "ruff check"
  .venv/bin/ruff check . || status=1
fi

if [ "$what" = all ] || [ "$what" = unit ]; then
  say "pytest (Python 3.11, .venv)"
  tools/env.sh python -m pytest -q -p no:cacheprovider test || status=1
fi

if [ "$what" = all ] || [ "$what" = py38 ]; then
  if [ -x .venv38/bin/python ]; then
    say "pytest, the runtime's tests (Python 3.8, runtime packages only)"
    .venv38/bin/python -m pytest -q -p no:cacheprovider test/sim test/perception \
      test/planning test/mapping test/policy test/package test/analysis/test_tables.py \
      || status=1
  else
    say "no .venv38: the Python 3.8 checks did not run"; status=1
  fi
fi

if [ "$what" = all ] || [ "$what" = ros ]; then
  say "rostest files, via catkin_make run_tests"
  expected=$(cat test/rostest/*.test | grep -c '<test ')
  results=build/ws/build/test_results
  rm -rf "$results"
  (cd build/ws && tools_env="$repo/tools/env.sh" && "$tools_env" catkin_make run_tests \
     -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$repo/build/run_tests.log" 2>&1) \
     || { tail -60 build/run_tests.log; status=1; }
  summary=$(tools/env.sh catkin_test_results "$results" 2>&1 | tail -1)
  echo "$summary"
  ran=$(echo "$summary" | sed -n 's/^Summary: \([0-9]*\) tests.*/\1/p')
  if ! echo "$summary" | grep -q ' 0 errors, 0 failures'; then
    tools/env.sh catkin_test_results --verbose "$results" | tail -40; status=1
  elif [ -z "$ran" ] || [ "$ran" -lt "$expected" ]; then
    echo "rostest ran ${ran:-no} test cases; the .test files declare $expected"; status=1
  fi
fi
exit $status
