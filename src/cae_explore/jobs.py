"""Independent jobs on Ray: on this computer or a cluster, each job's row appended to a CSV
as it finishes, resumable.

``run_jobs`` is what ``bench`` (one exploration trial per job) and ``sweep`` (one training
run and its evaluation per job) share. Ray schedules the jobs (one CPU each) and retries a
job whose worker process dies; this module keeps the table: a row is appended, flushed and
fsync'd the moment its job returns, a rerun into the same table skips the jobs whose rows
it holds, and a row is never written twice. A job that raises is reported and left out,
so that the next run does it again.

Ray is a development dependency (``requirements.txt``); the robot runtime never imports
this module.
"""
import csv
import io
import json
import os
import socket
from pathlib import Path

from .errors import CaeError, ParameterError
from .params import check_int

#: times Ray starts a job again after its worker process died (not after an exception)
MAX_RETRIES = 3


class JobsFailed(CaeError):
    """Some jobs raised: their keys and messages; the rows of the others are written."""

    def __init__(self, failures):
        self.failures = failures
        lines = [f"{', '.join(map(str, key))}: {message}" for key, message in failures]
        super().__init__(f"{len(failures)} job(s) failed (run again to retry them):\n  "
                         + "\n  ".join(lines))


def import_ray(command):
    """Ray, or a :class:`ParameterError` saying that ``command`` needs it."""
    try:
        import ray
    except ImportError:
        raise ParameterError(f"{command} runs its jobs on Ray, and Ray is not installed here "
                             "(it is in requirements.txt: the development environment)") from None
    return ray


def check_settings(out, settings):
    """Keep ``settings`` (a JSON-able dict: what every row of ``out`` depends on) in
    ``out/settings.json``; refuse, naming the setting, to add rows made otherwise."""
    path = Path(out) / "settings.json"
    settings = json.loads(json.dumps(settings))  # as it reads back (tuples become lists)
    if path.exists():
        held = json.loads(path.read_text())
        changed = sorted(k for k in set(held) | set(settings) if held.get(k) != settings.get(k))
        if changed:
            raise ParameterError(
                f"{out}: holds rows made with other settings ("
                + "; ".join(f"{k} was {held.get(k)!r}, now {settings.get(k)!r}"
                            for k in changed) + "); choose another --out or remove it")
    else:
        path.write_text(json.dumps(settings, indent=1, sort_keys=True) + "\n")


def read_rows(path, fields):
    """The complete rows of a CSV written by :func:`run_jobs` (a row cut short by a kill
    is dropped: its job runs again)."""
    if not Path(path).exists():
        return []
    text = Path(path).read_text()
    if text and not text.endswith("\n"):  # the last row was being written
        text = text[:text.rfind("\n") + 1]
    reader = csv.DictReader(io.StringIO(text, newline=""))
    if reader.fieldnames is None:
        return []
    if list(reader.fieldnames) != list(fields):
        raise ParameterError(f"{path}: columns {reader.fieldnames} are not {list(fields)}")
    return [row for row in reader if None not in row.values() and None not in row]


def check_address(address, command="jobs"):
    """``HOST:PORT`` of a Ray cluster's head that answers, else a :class:`ParameterError`
    (``ray.init`` would wait for it for ever)."""
    host, _, port = str(address).rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ParameterError(f"{command}.address: {address!r} is not HOST:PORT")
    try:
        socket.create_connection((host, int(port)), timeout=5.0).close()
    except OSError as exc:
        raise ParameterError(f"{command}.address: no Ray cluster answers at {address} "
                             f"({exc.strerror or exc}); start one with `ray start --head`"
                             ) from None
    return address


def _start(ray, workers, address):
    if ray.is_initialized():
        return False
    # Workers import this package from where this process does: a cluster's nodes need
    # the checkout at the same path (README: running on a cluster).
    source = str(Path(__file__).resolve().parent.parent)
    python_path = os.pathsep.join(p for p in (source, os.environ.get("PYTHONPATH")) if p)
    options = dict(log_to_driver=False, configure_logging=False,
                   runtime_env={"env_vars": {"PYTHONPATH": python_path, "OMP_NUM_THREADS": "1"}})
    if address:
        ray.init(address=address, **options)
    else:
        # "local": a Ray of its own, even where `ray start` left a cluster running
        ray.init(address="local", num_cpus=workers, include_dashboard=False, **options)
    return True


def run_jobs(function, jobs, key, path, fields, workers=1, address=None, progress=True,
             command="jobs", settings=None):
    """Run ``function(job)`` for each job not yet in the CSV ``path``; returns all rows.

    Args:
        function: a module-level function of one job, returning ``(row, files)``: ``row`` a
            dict with ``fields``, ``files`` a dict of paths relative to ``path``'s directory
            to bytes (written by this process, so that a cluster needs no shared disk).
        jobs: picklable job descriptions.
        key: ``key(row_or_job) -> tuple of str``, a job's identity, from a job or a row.
        workers: jobs at once (locally: Ray's CPUs; on a cluster: the cap on those running).
        address: ``HOST:PORT`` of a running Ray cluster (None: Ray on this computer).
        settings: what every row depends on, kept beside ``path`` (:func:`check_settings`)
            once Ray and the address are known to be there.

    Beside ``path``, ``nodes.csv`` says which Ray node ran each job (``job``: its key
    joined with ``/``).
    """
    check_int(f"{command}.workers", workers, 1, 1024)
    ray = import_ray(command)
    if address is not None:
        check_address(address, command)
    path = Path(path)
    if settings is not None:
        check_settings(path.parent, settings)
    rows = read_rows(path, fields)
    done = {key(r) for r in rows}
    todo = [job for job in jobs if key(job) not in done]
    write_rows(path, fields, rows)  # drops a row a kill cut short
    bar = _progress(len(jobs), len(jobs) - len(todo)) if progress else None
    failures = []
    started = _start(ray, workers, address) if todo else False
    try:
        remote = ray.remote(num_cpus=1, max_retries=MAX_RETRIES)(_on_node)
        waiting, running = list(reversed(todo)), {}
        nodes_path = path.parent / "nodes.csv"
        new_nodes = not nodes_path.exists()
        with open(path, "a", newline="") as table, open(nodes_path, "a", newline="") as nodes:
            writer, node_writer = csv.writer(table), csv.writer(nodes)
            if new_nodes:
                node_writer.writerow(["job", "node"])
            while waiting or running:
                while waiting and len(running) < workers:
                    job = waiting.pop()
                    running[remote.remote(function, job)] = job
                if bar is not None:
                    bar.set_postfix(failed=len(failures), running=len(running))
                ready, _ = ray.wait(list(running), num_returns=1)
                job = running.pop(ready[0])
                try:
                    (row, files), node = ray.get(ready[0])
                except Exception as error:  # the job's own error, or its worker died too often
                    failures.append((key(job), _message(error)))
                else:
                    for name, data in files.items():
                        (path.parent / name).parent.mkdir(parents=True, exist_ok=True)
                        (path.parent / name).write_bytes(data)
                    writer.writerow([row[k] for k in fields])
                    node_writer.writerow(["/".join(key(job)), node])
                    for f in (table, nodes):
                        f.flush()
                        os.fsync(f.fileno())
                    rows.append({k: str(row[k]) for k in fields})
                if bar is not None:
                    bar.update(1)
    finally:
        if bar is not None:
            bar.close()
        if started:
            ray.shutdown()
    if failures:
        raise JobsFailed(failures)
    return rows


def _on_node(function, job):
    """``function(job)`` and the id of the Ray node that ran it."""
    import ray
    return function(job), ray.get_runtime_context().get_node_id()


def write_rows(path, fields, rows):
    """Write ``rows`` (dicts with ``fields``) as the CSV ``path``, replacing it whole."""
    tmp = path.with_suffix(".tmp")
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fields)
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, path)


def _message(error):
    cause = getattr(error, "cause", None)  # RayTaskError wraps the job's own exception
    return f"{type(cause or error).__name__}: {cause or error}".splitlines()[0]


def _progress(total, done):
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=done, unit="job")
