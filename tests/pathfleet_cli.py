"""The ``pathfleet`` command as the tests run it: a child process, output captured."""

import subprocess
import sys


def pathfleet(*args):
    """``pathfleet args...`` in a child process: its ``CompletedProcess`` (text, not checked)."""
    return subprocess.run(
        [sys.executable, "-m", "experiments.cli", *map(str, args)], capture_output=True, text=True
    )
