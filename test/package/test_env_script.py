"""tools/env.sh passes a command's arguments through untouched (catkin's setup script,
which it sources, has an option parser of its own)."""
import subprocess

import pytest


def test_arguments_reach_the_command_untouched(repo):
    if not (repo / "build" / "ws" / "devel" / "setup.bash").is_file():
        pytest.skip("needs 'make setup' (make test runs it first)")
    args = ["--help", "--extend", "two words", "--local"]
    out = subprocess.run([str(repo / "tools" / "env.sh"), "/usr/bin/printf", "[%s]"] + args,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout == "".join(f"[{a}]" for a in args)
    assert "command not found" not in out.stderr


@pytest.mark.parametrize("preset, expected", [
    ({}, "127.0.0.1|"),                                    # nothing set: loopback
    ({"ROS_IP": "10.0.0.7"}, "10.0.0.7|"),                 # the robot's interface, kept
    ({"ROS_HOSTNAME": "robot.local"}, "|robot.local"),     # a hostname, kept (no ROS_IP)
])
def test_ros_stays_on_loopback_unless_an_interface_is_set(repo, preset, expected):
    if not (repo / "build" / "ws" / "devel" / "setup.bash").is_file():
        pytest.skip("needs 'make setup' (make test runs it first)")
    import os
    env = {k: v for k, v in os.environ.items() if k not in ("ROS_IP", "ROS_HOSTNAME")}
    env.update(preset)
    out = subprocess.run([str(repo / "tools" / "env.sh"), "/bin/sh", "-c",
                          'printf "%s|%s" "$ROS_IP" "$ROS_HOSTNAME"'],
                         capture_output=True, text=True, timeout=60, env=env)
    assert out.returncode == 0, out.stderr
    assert out.stdout == expected
