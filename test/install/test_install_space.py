"""The package as catkin installs it: ``catkin_make install`` into a fresh prefix, then
every sub-package imports from the install space (not the source tree) and
``explore.launch`` started from there brings up all three nodes, each publishing."""
import os
import shutil
import socket
import subprocess
import time
from pathlib import Path

import pytest

from repo_paths import REPO
SUBPACKAGES = sorted(p.parent.name for p in (REPO / "src" / "cae_explore").glob("*/__init__.py"))
SKIP = {"build", "runs", ".venv", ".venv38", ".git", "experiments"}

pytestmark = pytest.mark.skipif(shutil.which("catkin_make") is None,
                                reason="needs catkin (make setup installs it)")


def clean_env(tmp):
    """A shell with no workspace sourced: only what the install space gives."""
    return {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", str(tmp)),
            "ROS_HOME": str(tmp / "ros_home"), "ROS_LOG_DIR": str(tmp / "ros_home" / "log"),
            "OMP_NUM_THREADS": "1", "LANG": "C.UTF-8"}


def in_install(prefix, command, env, timeout=120, check=True):
    return subprocess.run(["bash", "-c", f"source {prefix}/setup.bash && {command}"], env=env,
                          cwd="/", capture_output=True, text=True, timeout=timeout, check=check)


@pytest.fixture(scope="module")
def install(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    package = tmp / "ws" / "src" / "cae_explore"
    package.mkdir(parents=True)
    for entry in REPO.iterdir():
        if entry.name not in SKIP and not entry.name.startswith("."):
            (package / entry.name).symlink_to(entry)
    prefix = tmp / "prefix"
    env = clean_env(tmp)
    build = subprocess.run(
        ["catkin_make", "install", f"-DCMAKE_INSTALL_PREFIX={prefix}",
         "-DPYTHON_EXECUTABLE=/usr/bin/python3", "-DCATKIN_ENABLE_TESTING=OFF"],
        cwd=tmp / "ws", env=env, capture_output=True, text=True, timeout=600)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    return prefix, env


def test_every_subpackage_imports_from_the_install_space(install):
    prefix, env = install
    assert {"analysis", "mapping", "perception", "planning", "policy", "ros", "sim"} <= \
        set(SUBPACKAGES)
    modules = ["cae_explore"] + [f"cae_explore.{name}" for name in SUBPACKAGES + ["msg"]]
    code = "; ".join(f"import {m}; print({m}.__file__)" for m in modules)
    out = in_install(prefix, f"python3 -c '{code}'", env).stdout.split()
    assert len(out) == len(modules)
    assert all(path.startswith(str(prefix)) for path in out), out


def test_the_data_files_come_from_the_install_space(install):
    prefix, env = install
    out = in_install(prefix, "python3 -c 'from cae_explore.resources import data_file; "
                             "print(data_file(\"models\", \"pretrained.npz\"))'", env).stdout
    assert Path(out.strip()) == prefix / "share" / "cae_explore" / "models" / "pretrained.npz"
    assert Path(out.strip()).is_file()


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def test_explore_launch_starts_every_node_from_the_install_space(install):
    prefix, env = install
    port = free_port()
    env = {**env, "ROS_MASTER_URI": f"http://localhost:{port}"}
    launch = subprocess.Popen(
        ["bash", "-c", f"source {prefix}/setup.bash && exec roslaunch -p {port} cae_explore "
                       "explore.launch real_time_factor:=2 shutdown_on_done:=false"],
        env=env, cwd="/", stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        start_new_session=True)
    try:
        deadline = time.monotonic() + 60.0  # roslaunch starts its own master first
        while in_install(prefix, "rostopic list", env, check=False).returncode != 0:
            assert launch.poll() is None, "roslaunch ended before its master came up"
            assert time.monotonic() < deadline, "no ROS master after 60 s"
            time.sleep(0.5)
        for topic in ("/scan", "/cae_explorer/status", "/cmd_vel"):  # sim, explorer, policy
            echo = in_install(prefix, f"rostopic echo -n 1 {topic}", env, timeout=90,
                              check=False)
            assert echo.returncode == 0 and "---" in echo.stdout, (topic, echo.stderr)
        nodes = in_install(prefix, "rosnode list", env).stdout.split()
        assert {"/cae_sim", "/cae_explorer", "/cae_policy"} <= set(nodes)
        info = in_install(prefix, "rosnode info /cae_explorer", env).stdout
        assert "Pid" in info
    finally:
        os.killpg(launch.pid, 2)
        try:
            launch.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, 9)
    assert "cannot start" not in launch.stdout.read()

