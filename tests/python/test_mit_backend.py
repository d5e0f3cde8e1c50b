"""The mit backend from Python (a build with MMC_CHEETAH_SOFTWARE=ON; ctest's mit label):
MIT's controller stands up and trots, and, since its globals would carry over, a second run
in the same process is refused with the reason."""
import os

import pytest

import cheetah_mmc as mmc

MIT = os.path.join(mmc.data_dir(), "experiments", "mit", "trot_in_place.yaml")
pytestmark = pytest.mark.mit


def test_mits_controller_trots_from_python_once_per_process():
    sim = mmc.Simulation(mmc.load_scenario(MIT, ["duration_s=11"]))
    summary = sim.run()
    assert summary["status"] == "completed"
    # measured over [10, 11) s: vx -0.02 m/s, mean pitch -0.06 deg
    assert abs(summary["steady"]["mean_vx_mps"]) < 0.06
    assert abs(summary["steady"]["mean_pitch_deg"]) < 0.3
    with pytest.raises(mmc.ConfigError, match="the mit backend runs once per process"):
        sim.reset()
    # and the simulation says so, rather than crash
    with pytest.raises(RuntimeError, match="its last reset\\(\\) failed"):
        sim.run()
