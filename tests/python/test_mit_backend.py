"""The mit backend from Python (a build with MMC_CHEETAH_SOFTWARE=ON; ctest's mit label):
MIT's controller stands up and trots, and, since its globals would carry over, a second run
in the same process is refused with the reason. MIT's plant takes a load at run time."""
import math
import os

import pytest

import cheetah_mmc as mmc

MIT = os.path.join(mmc.data_dir(), "experiments", "mit", "trot_in_place.yaml")
TROT = os.path.join(mmc.data_dir(), "experiments", "trot_in_place.yaml")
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


def test_mits_plant_takes_a_load_at_run_time():
    # our controller on MIT's plant; after 5 s the front legs' mass doubles
    sim = mmc.Simulation(mmc.load_scenario(TROT, ["plant.engine=mit", "duration_s=12"]), record_log=False)

    def mean_pitch_deg(steps):
        total = 0.0
        for _ in range(steps):
            sim.step(1)
            total += sim.state()["rpy"][1]
        return math.degrees(total / steps)

    sim.step(8000)
    before = mean_pitch_deg(2000)
    sim.set_load(front_leg_mass_scale=2.0)
    sim.step(6000)
    after = mean_pitch_deg(4000)
    # measured: 0.09 deg before, 2.77 deg nose-down over the last 2 s
    assert abs(before) < 0.3
    assert 2.2 < after < 3.4
    assert sim.load()["front_leg_mass_scale"] == 2.0
