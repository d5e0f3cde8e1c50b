import os

import pytest

# Under the sanitized build the sanitizers' runtime is preloaded into this interpreter
# (tests/CMakeLists.txt). The CLI the tests start carries its own, statically linked, and
# refuses a second: subprocesses run without the preload, except Python ones
# (python_env()).
PRELOAD = os.environ.pop("LD_PRELOAD", None)


def python_env():
    """The environment for a Python subprocess that imports the module."""
    env = dict(os.environ)
    if PRELOAD:
        env["LD_PRELOAD"] = PRELOAD
    return env


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: tens of simulated seconds; ctest's slow label, .ci/run only")
    config.addinivalue_line("markers", "mit: needs a build with MIT's Cheetah-Software; ctest's mit label")


@pytest.fixture(autouse=True)
def _in_tmp_path(tmp_path, monkeypatch):
    """Each test runs in its own folder: a run without an output folder saves its map
    (a relative motor_map.save_file) where it runs."""
    monkeypatch.chdir(tmp_path)
