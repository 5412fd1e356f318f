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
