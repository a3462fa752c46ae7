"""Shared helpers of the Python module's tests.

The references are the command line's own output (the sandbox program's state, trace and
PNG files and its error messages), never the module's: CTest passes the program's path
in SANDBOX_EXECUTABLE and the built module's folder in PYTHONPATH.
"""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BAD_SCENES = REPO / "tests" / "data" / "bad_scenes"


def sandbox_executable():
    path = os.environ.get("SANDBOX_EXECUTABLE")
    if not path:
        pytest.fail("SANDBOX_EXECUTABLE is not set (run these tests through ctest)")
    return path


def run_sandbox(*arguments, check=True):
    """Runs `sandbox ARGUMENTS...`; returns the finished process (text output)."""
    result = subprocess.run([sandbox_executable(), *map(str, arguments)], capture_output=True, text=True)
    if check and result.returncode != 0:
        pytest.fail(f"sandbox {' '.join(map(str, arguments))} failed ({result.returncode}): {result.stderr}")
    return result
