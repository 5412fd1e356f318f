"""bench on Ray: the rows of one worker with two, a killed run resumed without duplicates,
a trial whose worker process is killed run again, a cluster of two nodes used."""
import csv
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("ray")

from cae_explore import cli  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
BENCH = [str(REPO / "bin" / "cae-explore"), "bench"]
CORRIDOR = str(REPO / "worlds" / "corridor.yaml")  # about 4 s a trial with the simple controller
SIMPLE = ["--methods", "cae", "--controller", "simple"]


def rows(out):
    path = Path(out) / "results.csv"
    if not path.exists():
        return []
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f) if None not in r.values()]


def keys(table):
    return [(r["world"], r["method"], r["seed"]) for r in table]


def without_wall_time(table):
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in table]


def wait_for(condition, seconds, what):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        found = condition()
        if found:
            return found
        time.sleep(0.2)
    raise AssertionError(f"waited {seconds} s for {what}")


def stop(process):
    """Kill a process started in a session of its own and everything it started."""
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait(timeout=30)


def test_two_workers_give_the_rows_of_one(tmp_path):
    worlds = [str(REPO / "test" / "data" / w) for w in ("open_room.yaml", "u_trap.yaml")]
    argv = ["bench", *worlds, "--methods", "cae", "gdae", "--trials", "2",
            "--controller", "simple", "--out"]
    assert cli.main(argv + [str(tmp_path / "one"), "--workers", "1"]) == 0
    assert cli.main(argv + [str(tmp_path / "two"), "--workers", "2"]) == 0
    one, two = rows(tmp_path / "one"), rows(tmp_path / "two")
    assert len(one) == 8 and len(set(keys(one))) == 8
    assert without_wall_time(one) == without_wall_time(two)


def test_a_killed_bench_resumes_without_duplicates(tmp_path):
    out = tmp_path / "out"
    argv = BENCH + [CORRIDOR, *SIMPLE, "--trials", "4", "--workers", "1", "--out", str(out)]
    run = subprocess.Popen(argv, start_new_session=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
    try:
        wait_for(lambda: len(rows(out)) >= 1, 180, "a first row")
    finally:
        stop(run)
    before = rows(out)
    assert 1 <= len(before) < 4
    with open(out / "results.csv", "a") as f:  # as if killed while writing a row
        f.write("corridor,cae,3,reach")
    subprocess.run(argv, check=True, timeout=300, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    after = rows(out)
    assert sorted(keys(after)) == [("corridor", "cae", str(s)) for s in range(4)]
    assert all(row in after for row in before)  # the first run's rows, kept as they were
    assert "reached" in {r["outcome"] for r in after}


def processes_titled(title):
    found = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and (entry / "cmdline").read_bytes().startswith(
                    title.encode()):
                found.append(int(entry.name))
        except OSError:  # gone meanwhile
            pass
    return found


def parent_group(pid):
    """The process group of ``pid``'s parent (None once either is gone)."""
    try:
        parent = int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
        return os.getpgid(parent)
    except OSError:
        return None


def test_a_trial_whose_worker_is_killed_runs_again(tmp_path):
    out = tmp_path / "out"
    argv = BENCH + [CORRIDOR, *SIMPLE, "--trials", "3", "--workers", "1", "--out", str(out)]
    run = subprocess.Popen(argv, start_new_session=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True)
    try:
        def a_trial_worker():
            # Ray titles a worker by the task it runs; ours has its parent (the raylet)
            # in the bench's process group
            return [pid for pid in processes_titled("ray::_on_node")
                    if parent_group(pid) == run.pid]
        victim = wait_for(a_trial_worker, 180, "a worker running a trial")[0]
        os.kill(victim, signal.SIGKILL)
        _, err = run.communicate(timeout=300)
    finally:
        stop(run)
    assert run.returncode == 0, err
    table = rows(out)
    assert sorted(keys(table)) == [("corridor", "cae", str(s)) for s in range(3)]


def free_ports(n):
    sockets = [socket.socket() for _ in range(n)]
    for s in sockets:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in sockets]
    for s in sockets:
        s.close()
    return ports


def test_a_two_node_cluster_runs_a_bench_on_both_nodes(tmp_path):
    ray_cli = str(Path(sys.executable).parent / "ray")
    gcs, *ports = free_ports(5)
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    common = ["--num-cpus", "1", "--block", "--disable-usage-stats"]
    head = subprocess.Popen([ray_cli, "start", "--head", "--port", str(gcs),
                             "--include-dashboard", "false", "--node-manager-port", str(ports[0]),
                             "--object-manager-port", str(ports[1]), *common],
                            start_new_session=True, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    nodes = []
    try:
        wait_for(lambda: socket.socket().connect_ex(("127.0.0.1", gcs)) == 0, 60, "the head")
        nodes.append(subprocess.Popen([ray_cli, "start", "--address", f"127.0.0.1:{gcs}",
                                       "--node-manager-port", str(ports[2]),
                                       "--object-manager-port", str(ports[3]), *common],
                                      start_new_session=True, env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        count = [sys.executable, "-c", "import ray; ray.init(address='127.0.0.1:%d', "
                 "log_to_driver=False); print(sum(n['Alive'] for n in ray.nodes()))" % gcs]
        wait_for(lambda: subprocess.run(count, capture_output=True, text=True, env=env)
                 .stdout.strip() == "2", 90, "two live nodes")
        out = tmp_path / "out"
        subprocess.run(BENCH + [CORRIDOR, *SIMPLE, "--trials", "4", "--workers", "2",
                                "--address", f"127.0.0.1:{gcs}", "--out", str(out)],
                       check=True, timeout=300, env=env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
    finally:
        for process in nodes + [head]:
            stop(process)
    assert sorted(keys(rows(out))) == [("corridor", "cae", str(s)) for s in range(4)]
    with open(out / "nodes.csv", newline="") as f:
        placed = list(csv.DictReader(f))
    assert len(placed) == 4 and len({p["node"] for p in placed}) == 2


def test_an_address_without_a_cluster_is_named(capsys, tmp_path):
    port = free_ports(1)[0]
    assert cli.main(["bench", CORRIDOR, "--trials", "1", "--address", f"127.0.0.1:{port}",
                     "--out", str(tmp_path)]) == 1
    assert f"no Ray cluster answers at 127.0.0.1:{port}" in capsys.readouterr().err


def test_rows_made_with_other_settings_are_not_mixed(capsys, tmp_path):
    world = str(REPO / "test" / "data" / "open_room.yaml")
    argv = ["bench", world, *SIMPLE, "--trials", "1", "--workers", "1", "--out", str(tmp_path)]
    assert cli.main(argv) == 0
    capsys.readouterr()
    assert cli.main(argv + ["--time-limit", "30"]) == 1
    assert "holds rows made with other settings (time_limit was" in capsys.readouterr().err
    assert len(rows(tmp_path)) == 1


def test_a_trial_that_fails_is_named_and_the_others_are_kept(tmp_path):
    from cae_explore.analysis.benchmark import _key, _one
    from cae_explore.analysis.tables import FIELDS
    from cae_explore.jobs import JobsFailed, run_jobs
    job = {"world": "open_room", "path": str(REPO / "test" / "data" / "open_room.yaml"),
           "method": "cae", "seed": 0, "time_limit": 60.0, "policy": None, "shield": True,
           "bag": None}
    gone = {**job, "world": "gone", "path": str(tmp_path / "gone.yaml")}
    with pytest.raises(JobsFailed, match=r"gone, cae, 0: WorldError: .*gone.yaml"):
        run_jobs(_one, [job, gone], _key, tmp_path / "results.csv", FIELDS, workers=2,
                 progress=False)
    assert keys(rows(tmp_path)) == [("open_room", "cae", "0")]
