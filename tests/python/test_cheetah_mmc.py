"""The Python module against the CLI it mirrors: the same runs, the same errors."""
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import cheetah_mmc as mmc

CLI = os.environ["CHEETAH_MMC_CLI"]
PAPER = os.path.join(mmc.data_dir(), "experiments", "paper")
# 3 s with the heavy front legs, learning from 0.5 s: the map acts, learns and saves
LEARN = [f"{PAPER}/learn_in_place.yaml",
         ["profile=tuned", "duration_s=3", "motor_map.toggle_times_s=[0.5]", "log.window_settle_s=0.1", "seed=4",
          "motor_map.map.seed=4", "log.metrics_start_s=1"]]
TIMING = ("wall_time_s", "real_time_factor")


def cli_run(out, scenario, overrides):
    args = [CLI, "run", scenario, "--out", str(out), "--quiet"]
    for o in overrides:
        args += ["--set", o]
    return subprocess.run(args, capture_output=True, text=True)


def without_timing(summary):
    return {k: v for k, v in summary.items() if k not in TIMING}


def test_a_python_run_gives_the_cli_summary_bit_for_bit(tmp_path):
    assert cli_run(tmp_path / "cli", *LEARN).returncode == 0
    with open(tmp_path / "cli" / "summary.json") as f:
        cli = without_timing(json.load(f))
    scenario = mmc.load_scenario(*LEARN)
    assert without_timing(mmc.run(scenario, str(tmp_path / "py"))) == cli
    sim = mmc.Simulation(scenario)
    assert without_timing(sim.run()) == cli
    # the map learned the same: the saved files are byte-equal
    assert (tmp_path / "cli" / "map.bin").read_bytes() == (tmp_path / "py" / "map.bin").read_bytes()
    # the in-memory log is the CLI's log.csv (which keeps 9 significant digits)
    on_disk, in_memory = mmc.read_log(str(tmp_path / "cli" / "log.csv")), sim.log()
    assert list(on_disk) == list(in_memory)
    assert len(in_memory["t"]) == 301
    for name in ("pitch", "roll", "mm_fz_FR", "tau_FL_knee"):
        np.testing.assert_allclose(in_memory[name], on_disk[name], rtol=1e-8, atol=1e-12)


def test_info_gives_the_cli_info_dict_and_the_load_it_adds():
    overrides = ["load.front_leg_mass_scale=2"]
    cli = subprocess.run([CLI, "info"] + sum((["--set", o] for o in overrides), []),
                         capture_output=True, text=True, check=True)
    report = mmc.info(mmc.default_scenario(overrides))
    assert report == json.loads(cli.stdout)
    # the plant carries the front legs' links twice: 2 x 1.24 kg more on the Mini Cheetah
    added = report["total_mass_kg"]["plant"] - report["total_mass_kg"]["nominal"]
    front = [report["leg_link_mass_kg"][leg]["nominal"] for leg in ("FR", "FL")]
    assert added == pytest.approx(sum(front), rel=1e-9)
    assert 1.0 < added < 5.0
    assert mmc.info()["total_mass_kg"]["plant"] == pytest.approx(report["total_mass_kg"]["nominal"], rel=1e-12)


def test_stepping_reaches_the_state_that_running_does():
    scenario = mmc.load_scenario(*LEARN)
    stepped = mmc.Simulation(scenario, record_log=False)
    while stepped.step(777):
        pass
    ran = mmc.Simulation(scenario, record_log=False)
    assert without_timing(stepped.summary()) == without_timing(ran.run())
    np.testing.assert_array_equal(stepped.state()["q"], ran.state()["q"])
    # reset starts over: its first 1000 steps end where a new simulation's do
    stepped.reset()
    stepped.step(1000)
    fresh = mmc.Simulation(scenario, record_log=False)
    fresh.step(1000)
    assert stepped.time_s == fresh.time_s == pytest.approx(0.5)  # the tuned profile: 0.5 ms steps
    np.testing.assert_array_equal(stepped.state()["rpy"], fresh.state()["rpy"])


@pytest.mark.parametrize("override", ["load.payload_kg=30", "motor_map.mode=sometimes", "nonsense=1"])
def test_bad_input_raises_the_cli_message(tmp_path, override):
    scenario, overrides = LEARN
    cli = cli_run(tmp_path, scenario, overrides + [override])
    assert cli.returncode == 2
    with pytest.raises(mmc.ConfigError) as raised:
        mmc.load_scenario(scenario, overrides + [override])
    assert cli.stderr.strip() == f"error: {raised.value}"
    assert isinstance(raised.value, ValueError)


def test_set_load_tips_the_robot_and_names_bad_fields():
    scenario = mmc.load_scenario(f"{PAPER}/test_in_place.yaml",
                                 ["profile=tuned", "motor_map.mode=off", "load.front_leg_mass_scale=1",
                                  "plant.physics_dt_s=0.002"])
    sim = mmc.Simulation(scenario)
    sim.step(1000)  # 2 s
    level = sim.state()["rpy"][1]
    sim.set_load(payload_kg=3.0, payload_pos_m=[0.15, 0.0, 0.05])  # on the nose
    assert sim.load()["payload_kg"] == 3.0
    sim.step(1000)
    # nose-down is + pitch; measured 1.2 deg more
    assert 0.4 < np.degrees(sim.state()["rpy"][1] - level) < 3.6
    with pytest.raises(mmc.ConfigError, match=r"set_load: field 'leg_mass_scale\[1\] \(FL\)' is 20, allowed range \[0.1, 10\]"):
        sim.set_load(leg_mass_scale=[1, 20, 1, 1])
    with pytest.raises(mmc.ConfigError, match="unknown key 'mass'"):
        sim.set_load(mass=3)


def test_two_threads_run_two_simulations_side_by_side():
    scenario = mmc.load_scenario(*LEARN)
    alone = without_timing(mmc.Simulation(scenario, record_log=False).run())
    spans, results = {}, {}

    def work(name):
        sim = mmc.Simulation(scenario.with_overrides([]), record_log=False)
        start = time.monotonic()
        results[name] = without_timing(sim.run())
        spans[name] = (start, time.monotonic())

    threads = [threading.Thread(target=work, args=(n,)) for n in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results["a"] == alone and results["b"] == alone
    # with the GIL held, one run would end before the other began
    (a0, a1), (b0, b1) = spans["a"], spans["b"]
    overlap = min(a1, b1) - max(a0, b0)
    assert overlap > 0.5 * min(a1 - a0, b1 - b0)


def test_ctrl_c_stops_a_run_as_it_stops_the_cli_and_the_cli_resumes_it(tmp_path):
    scenario, overrides = LEARN
    long = mmc.load_scenario(scenario, overrides + ["duration_s=20"])
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        mmc.run(long, str(tmp_path))
    timer.join()
    with open(tmp_path / "summary.json") as f:
        stopped = json.load(f)
    assert stopped["status"] == "interrupted" and 0 < stopped["end_time_s"] < 20
    assert (tmp_path / "checkpoint.bin").exists()
    resumed = subprocess.run([CLI, "run", "--resume", str(tmp_path), "--quiet"], capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    with open(tmp_path / "summary.json") as f:
        assert json.load(f)["end_time_s"] == 20.0
    # and the next run is not stopped by the old request
    assert mmc.run(mmc.load_scenario(*LEARN))["status"] == "completed"


def test_the_map_learns_a_python_plant_and_its_weights_are_live_views():
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python"))
    import toy_plant

    motor_map = mmc.MotorMap(rows=10, cols=10, n_in=2, n_out=1, alpha=[0.5], epochs=300,
                             iterations_per_epoch=10, input_init_lo=[-2.0, -5.0],
                             input_init_hi=[2.0, 5.0], seed=1)
    weights = motor_map.output_weights
    assert weights.shape == (100, 1) and not weights.flags.writeable
    before = toy_plant.run(10.0)
    for _ in range(6):
        toy_plant.run(5.0, motor_map)
    # the view taken before learning shows what was learned: the offset's -3 N m
    assert -3.6 < weights.min() < -2.4
    motor_map.mode = "deploy"
    after = toy_plant.run(10.0, motor_map, learn=False)
    assert before > 15.0  # 16.6 deg: the disturbance over the PD's stiffness less gravity's
    assert after < 0.005  # deg; measured 0.0013


def test_the_phase_credit_learns_each_phase_bins_reward_change():
    motor_map = mmc.MotorMap(rows=3, cols=3, n_in=1, n_out=1, alpha=[1.0], phase_bins=2, seed=2)
    for k in range(400):
        # a reward that only the phase moves: +1 after an action at phase 0, -1 after one at 0.5
        motor_map.learn(np.zeros(1), float(k % 2), 0.5 * (k % 2))
    np.testing.assert_allclose(motor_map.phase_means, [1.0, -1.0], atol=0.02)


def test_map_errors_name_the_field_and_the_size():
    with pytest.raises(mmc.ConfigError, match=r"MotorMap: field 'rows' is 0, allowed range \[1, 1000\]"):
        mmc.MotorMap(rows=0)
    motor_map = mmc.MotorMap(n_in=2, n_out=12, rows=4, cols=4)
    with pytest.raises(mmc.ConfigError, match=r"MotorMap.lookup: input: an array of shape \(3,\); allowed: 2 real"):
        motor_map.lookup(np.zeros(3))


@pytest.mark.parametrize("bad, says", [
    (np.zeros((2, 1)), r"an array of shape \(2, 1\); allowed: 2 real numbers"),
    (np.array([1 + 2j, 0]), r"numbers of dtype complex128; allowed: 2 real numbers"),
    ([1j, 0.0], r"numbers of dtype complex128"),
    (["a", "b"], r"numbers of dtype <U1"),
    (np.array([True, False]), r"numbers of dtype bool"),
])
def test_a_map_input_must_be_a_real_vector(bad, says):
    motor_map = mmc.MotorMap(n_in=2, n_out=12, rows=4, cols=4)
    for call, name in ((lambda: motor_map.lookup(bad), "lookup"), (lambda: motor_map.learn(bad, 0.0), "learn"),
                       (lambda: motor_map.winner(bad), "winner")):
        with pytest.raises(mmc.ConfigError, match=f"MotorMap.{name}: input: " + says):
            call()
    # a list, a tuple and integer arrays are real vectors
    for good in ([0.1, 0.2], (0.1, 0.2), np.array([1, 0])):
        assert motor_map.lookup(good).shape == (12,)


def test_integer_parameters_beyond_64_bits_are_config_errors_naming_the_field():
    for big in (2 ** 63, 2 ** 64, -(2 ** 63) - 1):
        with pytest.raises(mmc.ConfigError, match=r"MotorMap: field 'rows' must be an integer in \[1, 1000\]"):
            mmc.MotorMap(rows=big)


def test_read_log_names_the_file_and_the_line(tmp_path):
    bad = tmp_path / "log.csv"
    bad.write_text("t,pitch\n0,1\n0.01,x\n")
    with pytest.raises(RuntimeError, match=r"log.csv: line 3: expected 2 numbers"):
        mmc.read_log(str(bad))


SHORT = ["duration_s=1", "log.metrics_start_s=0", "plant.physics_dt_s=0.002"]


def short_sim(record_log=False):
    return mmc.Simulation(mmc.load_scenario(f"{mmc.data_dir()}/experiments/trot_in_place.yaml", SHORT), record_log)


def test_one_simulation_shared_by_two_threads_takes_turns():
    # 200 interleaved step and reset calls on one object: each call waits for the other
    sim = short_sim()
    errors, calls = [], []

    def work(k):
        try:
            for i in range(100):
                if (i + k) % 5 == 0:
                    sim.reset()
                else:
                    sim.step(20)
                calls.append(k)
        except Exception as e:  # noqa: BLE001 - any error fails the test below
            errors.append(repr(e))

    threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == [] and len(calls) == 200
    # the object is whole: it still steps as a fresh one does
    sim.reset()
    sim.step(100)
    fresh = short_sim()
    fresh.step(100)
    np.testing.assert_array_equal(sim.state()["q"], fresh.state()["q"])


@pytest.mark.parametrize("value", [np.float32(1.5), np.float64(1.5), 1.5])
def test_set_load_takes_numpy_scalars_and_arrays(value):
    sim = short_sim()
    sim.set_load(payload_kg=value, payload_pos_m=np.array([0.1, 0.0, 0.05]), front_leg_mass_scale=np.int64(2))
    load = sim.load()
    assert load["payload_kg"] == 1.5 and load["payload_pos_m"] == [0.1, 0.0, 0.05]
    assert load["front_leg_mass_scale"] == 2.0


@pytest.mark.parametrize("call, error, says", [
    (lambda s: s.set_load(front_leg_mass_scale="2"), mmc.ConfigError,
     "field 'front_leg_mass_scale' must be a number, got the string \"2\""),
    (lambda s: s.set_load(payload_pos_m={"x": 1}), mmc.ConfigError, "payload_pos_m"),
    (lambda s: s.set_load(payload_kg=object()), TypeError, "field 'payload_kg' is a object"),
    (lambda s: s.step(-1), ValueError, r"step: n is -1, allowed range \[0, "),
    (lambda s: s.step(2 ** 63), ValueError, r"step: n is 9223372036854775808, allowed range"),
    (lambda s: s.step(1.5), TypeError, "step: n must be an integer number of steps, got float 1.5"),
])
def test_bad_simulation_input_names_it(call, error, says):
    with pytest.raises(error, match=says):
        call(short_sim())


def test_a_load_after_the_run_has_ended_is_refused():
    sim = short_sim()
    sim.run()
    with pytest.raises(RuntimeError, match=r"set_load: the run has ended .*reset\(\) starts it over"):
        sim.set_load(payload_kg=1.0)


def test_scenario_files_that_are_not_scenarios_name_the_problem(tmp_path):
    (tmp_path / "binary.yaml").write_bytes(b"a: 1\x00\x01\x02\xff")
    cases = [(lambda: mmc.load_scenario(str(tmp_path / "binary.yaml")), "binary.yaml: not YAML text"),
             (lambda: mmc.load_scenario(str(tmp_path)), f"{tmp_path}: is a directory, not a file"),
             (lambda: mmc.parse_scenario(""), "<string>: the scenario is empty")]
    for call, says in cases:
        with pytest.raises(mmc.ConfigError) as raised:
            call()
        assert says in str(raised.value)


@pytest.mark.parametrize("call, says", [
    (lambda: mmc.MotorMap(alpha=[1, 2]), "field 'alpha' has 2 entries; allowed: 1"),
    (lambda: mmc.MotorMap().lookup([float("nan"), 0.0]), "lookup: input: a value is NaN or infinite"),
    (lambda: mmc.MotorMap().winner([float("inf"), 0.0]), "winner: input: a value is NaN or infinite"),
    (lambda: mmc.MotorMap().learn([0.0, 0.0], 0.0, phase=5), r"learn: phase is 5.0, allowed range \[0, 1\)"),
    (lambda: mmc.MotorMap().learn([0.0, 0.0], 0.0, phase=-1), r"learn: phase is -1.0"),
    (lambda: mmc.MotorMap().learn([0.0, 0.0], 0.0, phase=float("nan")), r"learn: phase is nan"),
    (lambda: mmc.MotorMap().learn([0.0, 0.0], float("inf")), "learn: reward is NaN or infinite"),
])
def test_map_library_input_is_checked(call, says):
    with pytest.raises(ValueError, match=says):
        call()


def test_the_fuzzers_scenario_corpus_replays_through_the_module():
    # every input that once broke the C++ loader: a scenario or a ConfigError, nothing else
    corpus = os.path.join(os.path.dirname(__file__), "..", "fuzz", "corpus", "scenario")
    files = sorted(os.listdir(corpus))
    assert len(files) > 5
    for name in files:
        with open(os.path.join(corpus, name), "rb") as f:
            text = f.read().decode("utf-8", "replace")
        try:
            mmc.parse_scenario(text)
        except mmc.ConfigError:
            pass


def test_seeds_draw_a_loaded_maps_exploration(tmp_path):
    # three seeds learning on from one map differ; a seed's resume is its own run again
    scenario, overrides = LEARN
    assert cli_run(tmp_path / "learned", scenario, overrides).returncode == 0
    logs = []
    for seed in (1, 2, 3):
        sets = overrides + [f"seed={seed}", f"motor_map.map.seed={seed}", "motor_map.mode=never_ending",
                            f"motor_map.load_file={tmp_path}/learned/map.bin"]
        assert cli_run(tmp_path / f"s{seed}", scenario, sets).returncode == 0
        logs.append((tmp_path / f"s{seed}" / "log.csv").read_bytes())
        with open(tmp_path / f"s{seed}" / "summary.json") as f:
            assert json.load(f)["motor_map"]["exploration_seed"] == seed
    assert len(set(logs)) == 3


def test_ten_times_the_maps_output_is_clamped_to_the_robots_limit(tmp_path):
    """The controller's safety stage acts in a stepped Simulation as in the CLI's run."""
    mmc.run(mmc.load_scenario(f"{PAPER}/learn_in_place.yaml", ["profile=tuned", "duration_s=7",
                                                               "log.metrics_start_s=4"]), str(tmp_path))
    x10 = mmc.load_scenario(f"{PAPER}/test_in_place.yaml", [
        "profile=tuned", f"motor_map.load_file={tmp_path}/map.bin", "motor_map.enabled=true",
        "motor_map.toggle_times_s=[]", "motor_map.output_scale=[10, 10, 10]", "motor_map.max_force_n=500",
        "duration_s=3", "log.metrics_start_s=1"])
    sim = mmc.Simulation(x10)
    while sim.step(100):
        pass
    limit = json.loads(subprocess.run([CLI, "info"], capture_output=True, text=True, check=True).stdout)[
        "description"]["compensation_max_force_n"]
    log = sim.log()
    peak = max(np.sqrt(sum(log[f"comp_f{a}_{leg}"] ** 2 for a in "xyz")).max() for leg in ("FR", "FL", "HR", "HL"))
    assert sim.summary()["safety"]["norm_clamped_steps"] > 1000  # measured 3127 of 6000
    assert 0.99 * limit < peak <= limit * (1 + 1e-9)
