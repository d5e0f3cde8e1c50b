"""The owner's bench (a build with MMC_CHEETAH_SOFTWARE=ON; ctest's mit label): the CLI as
the simulator host (locomotion.backend: mit_ctrl, plant.engine: mit) and a separately
started mmc_ctrl, talking through MIT's shared memory, as two processes. The robot stands
up and trots, the map learns and is then deployed, and the gamepad's B switches it off
within one tick; a killed mmc_ctrl leaves the host with a clear error and the map whole,
a killed host leaves mmc_ctrl exiting cleanly."""
import csv
import json
import math
import os
import signal
import subprocess
import time

import pytest

import cheetah_mmc as mmc

CLI = os.environ["CHEETAH_MMC_CLI"]
CTRL = os.environ.get("MMC_CTRL", "")
BENCH = os.path.join(mmc.data_dir(), "experiments", "mit", "bench")
pytestmark = pytest.mark.mit


class Bench:
    """One host and one mmc_ctrl, each writing its output to files in `folder`."""

    def __init__(self, folder, scenario, parameters, overrides=()):
        self.folder = folder
        self.map = folder / "map.bin"
        self.out = folder / "host"
        self.host_err = folder / "host.err"
        args = [CLI, "run", os.path.join(BENCH, scenario), "--out", str(self.out), "--quiet"]
        for o in overrides:
            args += ["--set", o]
        self.host = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=open(self.host_err, "w"))
        self.ctrl = None
        self.ctrl_out = folder / "ctrl.out"
        self.parameters = os.path.join(BENCH, parameters)

    def wait_for_host(self, timeout_s=20):
        deadline = time.monotonic() + timeout_s
        while "[host] waiting" not in self.host_err.read_text():
            assert self.host.poll() is None, self.host_err.read_text()
            assert time.monotonic() < deadline, "the host never waited for a controller"
            time.sleep(0.05)

    def start_ctrl(self, map_file=None):
        self.wait_for_host()
        self.ctrl = subprocess.Popen([CTRL, "m", "s", "--parameters", self.parameters, "--map",
                                      str(map_file or self.map)],
                                     stdout=open(self.ctrl_out, "w"), stderr=subprocess.STDOUT)

    def wait_for_map(self, timeout_s=120):
        """Until mmc_ctrl's first save (10 s of its time, once the map is on at 10 s)."""
        deadline = time.monotonic() + timeout_s
        while not self.map.exists():
            assert self.host.poll() is None and self.ctrl.poll() is None, self.host_err.read_text()
            assert time.monotonic() < deadline, "mmc_ctrl never saved its map"
            time.sleep(0.05)

    def finish(self, timeout_s=240):
        return self.host.wait(timeout_s), self.ctrl.wait(timeout_s)

    def log(self):
        with open(self.out / "log.csv") as f:
            return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]

    def summary(self):
        return json.loads((self.out / "summary.json").read_text())


def map_force_n(row):
    """The map's forces summed over the legs, as the host read them from mmc_ctrl, N."""
    return sum(math.sqrt(sum(row[f"comp_f{a}_{leg}"] ** 2 for a in "xyz")) for leg in ("FR", "FL", "HR", "HL"))


def mean_pitch_deg(rows, t0, t1):
    pitch = [r["pitch"] for r in rows if t0 <= r["t"] < t1]
    return math.degrees(sum(pitch) / len(pitch))


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    """The bench's first half: 60 s, the map learning from 10 s, saved by mmc_ctrl."""
    assert CTRL, "MMC_CTRL names the mmc_ctrl executable"
    bench = Bench(tmp_path_factory.mktemp("learn"), "learn.yaml", "learn.mmc.yaml")
    bench.start_ctrl()
    assert bench.finish() == (0, 0), bench.host_err.read_text()
    return bench


def test_the_map_learns_beside_mmc_ctrl(learned):
    rows = learned.log()
    assert learned.summary()["status"] == "completed"
    # MIT's start-up and trot with the map switched off: no force before 10 s
    assert max(map_force_n(r) for r in rows if r["t"] < 10.0) == 0.0
    # measured: 53 N summed over the legs, on average from 10 s on
    learning = [map_force_n(r) for r in rows if r["t"] > 10.01]
    assert 20.0 < sum(learning) / len(learning) < 150.0
    # the map saved by mmc_ctrl is whole
    assert mmc.MotorMap.load(str(learned.map)) is not None
    assert "Transitioned to exit mode" in learned.ctrl_out.read_text()


def test_the_deployed_map_obeys_the_gamepad_within_one_tick(learned, tmp_path):
    bench = Bench(tmp_path, "deploy.yaml", "deploy.mmc.yaml")
    bench.start_ctrl(map_file=learned.map)
    assert bench.finish() == (0, 0), bench.host_err.read_text()
    rows = bench.log()
    tick = 0.002
    # B at 20 s: from the next tick on, no force at all; A at 25 s: back the next tick
    assert all(map_force_n(r) == 0.0 for r in rows if 20.0 + tick - 1e-9 <= r["t"] < 25.0)
    assert map_force_n(next(r for r in rows if r["t"] > 25.0 + tick - 1e-9)) > 0.0
    # measured, front legs x2: 6.08 deg nose-down with the map off, -0.50 deg with it on
    on, off = mean_pitch_deg(rows, 14.0, 20.0), mean_pitch_deg(rows, 22.0, 25.0)
    assert 4.0 < off < 8.0
    assert abs(on) < 1.0


def learning_bench_with_one_killed(folder, which):
    """A learning bench whose host or mmc_ctrl (`which`) is killed a second after the
    map's first save; returns the bench and the time of the kill."""
    bench = Bench(folder, "learn.yaml", "learn.mmc.yaml")
    bench.start_ctrl()
    bench.wait_for_map()
    time.sleep(1.0)
    getattr(bench, which).send_signal(signal.SIGKILL)
    return bench, time.monotonic()


def test_a_killed_mmc_ctrl_leaves_a_clear_error_and_the_map_whole(tmp_path):
    bench, _ = learning_bench_with_one_killed(tmp_path, "ctrl")
    rc = bench.host.wait(30)
    err = bench.host_err.read_text()
    assert rc == 1, err
    assert "the controller did not answer within 1 s" in err
    assert not (bench.out / "log.csv").exists() and not (bench.out / "summary.json").exists()
    assert mmc.MotorMap.load(str(bench.map)) is not None
    assert not os.path.exists("/dev/shm/development-simulator")


def test_a_killed_host_leaves_mmc_ctrl_exiting_cleanly(tmp_path):
    bench, killed = learning_bench_with_one_killed(tmp_path, "host")
    assert bench.ctrl.wait(30) == 0
    # it polls the host's lock every 100 ms
    assert time.monotonic() - killed < 2.0
    assert "the simulator host has gone; the map is saved" in bench.ctrl_out.read_text()
    assert mmc.MotorMap.load(str(bench.map)) is not None


def test_a_host_without_a_controller_says_so(tmp_path):
    run = subprocess.run([CLI, "run", os.path.join(BENCH, "learn.yaml"), "--out", str(tmp_path / "host"),
                          "--set", "mit_ctrl.connect_timeout_s=0.5"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 1
    assert "no controller attached to shared memory 'development-simulator' within 0.5 s" in run.stderr
    assert not os.path.exists("/dev/shm/development-simulator")


def test_the_scenarios_map_is_refused_beside_mmc_ctrl(tmp_path):
    run = subprocess.run([CLI, "run", os.path.join(BENCH, "learn.yaml"), "--out", str(tmp_path / "host"),
                          "--set", "motor_map.mode=learn", "--set", "motor_map.enabled=true"],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert "field 'motor_map.mode' switches on motor_map, which locomotion.backend: mit_ctrl does not run" in run.stderr
    assert not (tmp_path / "host").exists()
