#!/usr/bin/env python3
"""Write the description of the machine a result was made on (``machine.md``).

  tools/env.sh python tools/machine_info.py results/NAME/machine.md

Processor, cores, memory, operating system, Python and the numerical libraries (numpy's
vectorised maths and OpenBLAS pick kernels by processor, so a trial can differ in the last
bit between processors; ``OPENBLAS_CORETYPE`` is recorded when set).
"""
import os
import platform
import sys
from pathlib import Path


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def memory_gib():
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                return f"{int(line.split()[1]) / 2 ** 20:.0f} GiB"
    except OSError:
        pass
    return "unknown"


def versions():
    out = {"python": platform.python_version()}
    for name in ("numpy", "scipy", "torch"):
        try:
            out[name] = __import__(name).__version__
        except ImportError:
            continue
    return out


def describe():
    try:
        os_name = platform.freedesktop_os_release().get("PRETTY_NAME", platform.system())
    except (OSError, AttributeError):
        os_name = platform.system()
    lines = ["# Machine", "",
             f"- Processor: {cpu_model()} ({platform.machine()}), {os.cpu_count()} cores",
             f"- Memory: {memory_gib()}",
             f"- System: {os_name}, kernel {platform.release()}",
             "- Software: " + ", ".join(f"{k} {v}" for k, v in versions().items()),
             f"- OPENBLAS_CORETYPE: {os.environ.get('OPENBLAS_CORETYPE', 'not set')}",
             "- Threads: one per process (OMP_NUM_THREADS="
             f"{os.environ.get('OMP_NUM_THREADS', 'not set')})"]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: machine_info.py OUT.md")
    Path(sys.argv[1]).write_text(describe())
    print(describe(), end="")
