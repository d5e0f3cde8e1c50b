"""The examples as a user runs them, judged by what they print."""
import os
import re
import subprocess
import sys

import pytest

from conftest import python_env

EXAMPLES = os.environ["MMC_EXAMPLES_DIR"]


@pytest.mark.slow
def test_learn_in_place_cuts_most_of_the_lean():
    out = subprocess.run([sys.executable, os.path.join(EXAMPLES, "learn_in_place.py")], capture_output=True,
                         text=True, check=True, env=python_env()).stdout
    off = float(re.search(r"map off: mean pitch ([-+.\d]+) deg", out).group(1))
    on = float(re.search(r"map on : mean pitch ([-+.\d]+) deg", out).group(1))
    # the load's lean under MPC-WBIC alone is about 3 deg nose-down (pitch > 0)
    assert 2.0 < off < 4.5, out
    assert abs(on) < 0.3 * off, out
