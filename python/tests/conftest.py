"""Shared fixtures: where the sources, the command-line tool and the C++ reference helper are.

ctest sets COOPDYN_SOURCE, COOPDYN_BINARY and COOPDYN_PYTHON_REFERENCE; run by hand, the paths
default to the source tree and its build/ folder."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("COOPDYN_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("COOPDYN_BINARY", SOURCE / "build" / "coopdyn"))
REFERENCE = pathlib.Path(os.environ.get("COOPDYN_PYTHON_REFERENCE", SOURCE / "build" / "python" / "coopdyn_python_reference"))
EXAMPLES = SOURCE / "examples"


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES


@pytest.fixture(scope="session")
def cli():
    """Runs the command-line tool; returns the CompletedProcess."""

    def run(*args, cwd=None):
        return subprocess.run([str(BINARY), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300)

    return run


@pytest.fixture(scope="session")
def cpp_reference():
    """Asks the C++ helper for the library's results on one request (a dict); returns its answer."""
    helper = subprocess.Popen([str(REFERENCE)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def ask(request):
        helper.stdin.write(json.dumps(request) + "\n")
        helper.stdin.flush()
        return json.loads(helper.stdout.readline())

    yield ask
    helper.stdin.close()
    helper.wait(timeout=10)
