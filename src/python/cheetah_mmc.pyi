"""cheetah_mmc: a Mini Cheetah trotting in MuJoCo under convex MPC + WBIC, with the
motor map controller that learns to cancel an unmodelled load.

The scenario loader is the CLI's: the same strict YAML, the same ``--set KEY=VALUE``
overrides and the same error text, raised as :class:`ConfigError`. ``Simulation.run``,
``Simulation.step`` and :func:`run` release the GIL, so simulations in several threads
run side by side; Ctrl-C interrupts them between chunks of steps.

Frames: W is the world (z up), B the body (x forward, y left, z up). Angles are in rad,
positions in m, velocities in m/s and rad/s, forces in N, torques in N m. Legs are in
the robot's order (FR, FL, HR, HL for the Mini Cheetah); joints leg-major (ab/ad, hip,
knee).
"""

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

class ConfigError(ValueError):
    """Bad input: names the file (or call), the field and the allowed range."""

class Scenario:
    """Everything one run needs, resolved: defaults, profile, file and overrides."""

    name: str
    seed: int
    duration_s: float
    @property
    def profile(self) -> str: ...
    @property
    def controller(self) -> str: ...
    def to_yaml(self) -> str:
        """The fully resolved scenario, as the CLI saves it in scenario.resolved.yaml."""
    def with_overrides(self, overrides: List[str]) -> "Scenario":
        """A copy with ``KEY=VALUE`` overrides applied and validated."""

def load_scenario(path: str, overrides: List[str] = []) -> Scenario:
    """Loads a scenario file with ``KEY=VALUE`` overrides (``cheetah-mmc run PATH --set ...``).

    Raises ConfigError naming the file and field on any problem."""

def parse_scenario(text: str, overrides: List[str] = [], source: str = "<string>") -> Scenario:
    """The same for YAML text; ``source`` names it in errors; relative paths are taken
    from the working folder."""

def default_scenario(overrides: List[str] = []) -> Scenario:
    """The defaults with overrides only."""

def run(scenario: Scenario, out_dir: str = "") -> Dict[str, Any]:
    """Runs a scenario exactly as ``cheetah-mmc run`` does and returns its summary.json
    as a dict. With ``out_dir`` it writes the same files there (log.csv, summary.json,
    scenario.resolved.yaml, the map). Releases the GIL. Ctrl-C stops it as it stops the
    CLI, with its results so far and a checkpoint written, then raises KeyboardInterrupt."""

def info(scenario: Optional[Scenario] = None) -> Dict[str, Any]:
    """The robot report of the scenario's robot (the defaults' without one), as the CLI's
    `info` prints it: masses nominal and loaded, the derived description, per leg its foot,
    joints and stand torques, and the controller's numbers as the scenario runs them."""
    ...

def read_log(path: str) -> Dict[str, FloatArray]:
    """A run's log.csv as one 1-D array per column (``t``, ``roll``, ``pitch``, ...;
    units in log.units.json beside it). Raises RuntimeError naming the file and line."""

def data_dir() -> str:
    """The shipped data folder (models/, experiments/): $CHEETAH_MMC_DATA, the build
    tree's or the install's share/cheetah-mmc."""

def paper_reward(e_deg: float, edot_deg_s: float, beta: float = 0.001) -> float:
    """The paper's reward: R = -e^2 - beta edot^2 / (e^4 + 1), e in deg, edot in deg/s."""

class Simulation:
    """One robot under its controller, stepped at the scenario's physics rate
    (plant.physics_dt_s). The controller sees the nominal model only; set_load changes
    the plant."""

    def __init__(self, scenario: Scenario, record_log: bool = True) -> None:
        """``record_log`` keeps the log's rows (every log.period_s) in memory for log()."""
    def reset(self) -> None:
        """Back to the scenario's start: a fresh plant, controller, map and log. If the
        scenario cannot start again (the mit backend runs once per process), it raises
        ConfigError, and the simulation then raises RuntimeError on every use."""
    def step(self, n: int = 1) -> bool:
        """Up to n physics steps; False once the run has ended (its duration, a fall, a
        divergence). Releases the GIL."""
    def run(self) -> Dict[str, Any]:
        """Steps to the end and returns the summary (the CLI's summary.json). Releases
        the GIL."""
    def summary(self) -> Dict[str, Any]:
        """The ended run's summary; RuntimeError before its end."""
    def state(self) -> Dict[str, Any]:
        """The true state now.

        time_s: float; rpy (3,) rad (pitch + is nose-down); p_WB (3,) m; v_WB (3,) m/s;
        w_B (3,) rad/s; q, qd, tau (12,) rad, rad/s, N m; contact (4,) bool;
        p_WF (4, 3) foot positions in W, m; compensation_f_B (4, 3) N, the compensators'
        (the motor map's) stance forces in B, applied as J^T f; map_on: bool;
        map_updates: int; load_events_applied: int."""
    def set_load(self, **fields: Any) -> None:
        """Replaces the plant's load now, from the nominal masses up, with the scenario's
        ``load`` fields: front_leg_mass_scale, rear_leg_mass_scale, leg_mass_scale
        (4 values), payload_kg, payload_pos_m (3 values, in B). Unknown fields and values
        out of range raise ConfigError. The controller is not told."""
    def load(self) -> Dict[str, Any]:
        """The plant's load now, as set_load takes it."""
    def log(self) -> Dict[str, FloatArray]:
        """The rows recorded so far, one 1-D array per log column (as read_log gives)."""
    @property
    def time_s(self) -> float: ...
    @property
    def ended(self) -> bool: ...
    @property
    def scenario(self) -> Scenario: ...

class MotorMap:
    """A Kohonen self-organising map with a reward-learned output layer, robot-agnostic:
    inputs and outputs are plain vectors (see docs/METHOD.md for the equations).

    Keyword arguments are the scenario's ``motor_map.map`` fields (rows, cols, n_in,
    n_out, eta_in, eta_out, radius, epochs, alpha, sigma, input_scale, seed, ...),
    validated as the scenario loader does: ConfigError names the field."""

    def __init__(self, **params: Any) -> None: ...
    @staticmethod
    def load(path: str) -> "MotorMap":
        """A map saved by save() or by a run (map.bin); a file that is no map raises ConfigError naming it."""
    def save(self, path: str) -> None:
        """Writes the versioned binary file atomically."""
    def lookup(self, input: npt.ArrayLike) -> FloatArray:
        """Deploy: the winner's output (n_out,), no noise, no learning."""
    def learn(self, input: npt.ArrayLike, reward: float, phase: float = 0.0) -> FloatArray:
        """One learning iteration: credits the previous action with the reward's
        increase, then returns the perturbed output (n_out,) to apply until the next
        call. ``reward`` is the reward of the state ``input`` describes; ``phase`` in
        [0, 1) is a periodic task's phase now, which the phase credit (``phase_bins``
        > 0) bins."""
    def winner(self, input: npt.ArrayLike) -> int:
        """The winning neuron, i = row * cols + col."""
    def clear_pending(self) -> None:
        """Forgets the action awaiting its reward."""
    mode: str
    """learn | deploy | never_ending"""
    @property
    def n_in(self) -> int: ...
    @property
    def n_out(self) -> int: ...
    @property
    def shape(self) -> Tuple[int, int]: ...
    @property
    def input_weights(self) -> FloatArray:
        """(rows * cols, n_in), a read-only view of the map's own weights."""
    @property
    def output_weights(self) -> FloatArray:
        """(rows * cols, n_out), a read-only view."""
    @property
    def baselines(self) -> FloatArray: ...
    @property
    def gains(self) -> FloatArray: ...
    @property
    def phase_means(self) -> FloatArray:
        """(phase_bins,), the phase credit's running mean of the reward's increase per bin."""
    @property
    def iteration(self) -> int: ...
    @property
    def epoch(self) -> int: ...
    @property
    def updates(self) -> int: ...
    @property
    def eta_in_now(self) -> float: ...
    @property
    def eta_out_now(self) -> float: ...
    @property
    def radius_now(self) -> float: ...
