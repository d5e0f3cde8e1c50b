"""The figures of the README and docs/, drawn from the runs of the sweeps (their logs) and
from the snapshots in docs/data/. results.py --collect calls draw_all; each figure is
skipped, with a line saying so, when its runs are not there."""
import csv
import glob
import math
import os

import pandas as pd

from evidence import column, stats

DEG = 180.0 / math.pi


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _log(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def _save(fig, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.tight_layout()
    fig.savefig(path + ".tmp.png", dpi=100)
    os.replace(path + ".tmp.png", path)
    print(f"figures: wrote {os.path.relpath(path)}")


def learning_seeds(out_root, folder):
    """Fig. 7: the reward per epoch while learning, its mean and variance over seeds."""
    curves = []
    for path in sorted(glob.glob(os.path.join(out_root, "reproduce", "seed_*", "learn", "log.csv"))):
        log, bins = _log(path), {}
        for t, on, r in zip(log["t"], log["mm_on"], log["mm_reward"]):
            if on > 0:
                bins.setdefault(int(t * 10 + 1e-6), []).append(r)
        curves.append({k: sum(v) / len(v) for k, v in bins.items()})
    if len(curves) < 2:
        return print("figures: learning_seeds.png skipped (no learning runs)")
    keys = sorted(set.intersection(*[set(c) for c in curves]))
    mean = [sum(c[k] for c in curves) / len(curves) for k in keys]
    var = [sum((c[k] - m) ** 2 for c in curves) / (len(curves) - 1) for k, m in zip(keys, mean)]
    epochs = [k - keys[0] + 1 for k in keys]
    plt = _plt()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 4), sharex=True)
    a1.plot(epochs, mean, color="tab:purple", lw=0.8)
    a1.set_ylabel("reward mean")
    a1.set_title(f"learning in place, front legs x2: reward over {len(curves)} seeds, per epoch", fontsize=10)
    a2.plot(epochs, var, color="tab:gray", lw=0.8)
    a2.set_yscale("log")
    a2.set_ylabel("reward variance")
    a2.set_xlabel("epoch (10 iterations, 0.1 s)")
    _save(fig, os.path.join(folder, "learning_seeds.png"))
    plt.close(fig)


def onoff_attitude(out_root, folder):
    """Fig. 9 with roll beside pitch: the recommended map switched on and off in place, and
    the map applied as the paper applies it, always on."""
    onoff = os.path.join(out_root, "reproduce", "seed_1", "inplace_onoff", "log.csv")
    raw = os.path.join(out_root, "reproduce", "seed_1", "inplace_raw", "log.csv")
    if not (os.path.isfile(onoff) and os.path.isfile(raw)):
        return print("figures: onoff_attitude.png skipped (no in-place runs)")
    a, b = _log(onoff), _log(raw)
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(7, 3.6), sharex=True)
    for ax, key, label in ((axes[0], "pitch", "pitch [deg]"), (axes[1], "roll", "roll [deg]")):
        ax.plot(b["t"], [x * DEG for x in b[key]], color="tab:red", lw=0.6, alpha=0.7,
                label="map as the paper applies it, always on")
        ax.plot(a["t"], [x * DEG for x in a[key]], color="tab:blue", lw=0.8, label="recommended map, on / off")
        on = [t for t, m in zip(a["t"], a["mm_on"]) if m > 0]
        if on:
            for start, end in _spans(a["t"], a["mm_on"]):
                ax.axvspan(start, end, color="tab:green", alpha=0.08, lw=0)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[0].set_title("in place, front legs x2 (shaded: the recommended map on)", fontsize=10)
    axes[1].set_xlabel("t [s]")
    _save(fig, os.path.join(folder, "onoff_attitude.png"))
    plt.close(fig)


def _spans(t, flag):
    spans, start = [], None
    for ti, f in zip(t, flag):
        if f > 0 and start is None:
            start = ti
        if f <= 0 and start is not None:
            spans.append((start, ti))
            start = None
    if start is not None:
        spans.append((start, t[-1]))
    return spans


def every_method(data, folder):
    """The RMS attitude error of every method in place, at 1 m/s and on the slopes."""
    path = os.path.join(data, "reproduce_tuned.csv")
    if not os.path.isfile(path):
        return print("figures: every_method.png skipped (no snapshot)")
    from results import METHODS  # noqa: E402
    df = pd.read_csv(path, low_memory=False)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.5, 3.4))
    settings = [("inplace", "in place"), ("walk", "1 m/s"), ("slopes", "slopes")]
    methods = [(m, label) for m, label in METHODS if (df["name"] == f"inplace_{m}").any()]
    width = 0.8 / len(settings)
    for k, (key, label) in enumerate(settings):
        means, sds = [], []
        for m, _ in methods:
            rows = df[(df["name"] == f"{key}_{m}") & (df["status"] == "completed")]
            mean, sd = stats(column(rows, "steady.rms_attitude_deg"))
            means.append(mean)
            sds.append(0.0 if math.isnan(sd) else sd)
        ax.bar([j + (k - 1) * width for j in range(len(methods))], means, width, yerr=sds, capsize=2, label=label)
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels([label.replace(", ", ",\n") for _, label in methods], rotation=35, ha="right", fontsize=6)
    ax.set_ylabel("RMS attitude error [deg]")
    ax.set_title("every method, front legs x2 (mean and sd over seeds)", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    _save(fig, os.path.join(folder, "every_method.png"))
    plt.close(fig)


def rocking(out_root, folder):
    """One second of the trot in place: the roll, and the roll moment of the map's stance
    forces, applied as the paper does and as recommended."""
    runs = [("map_raw", "as the paper applies it", "tab:red"), ("map", "recommended", "tab:blue")]
    logs = {}
    for point, _, _ in runs:
        path = os.path.join(out_root, "sweeps", "rocking", f"{point}_gait=trot", "seed_1", "log.csv")
        if not os.path.isfile(path):
            return print("figures: rocking.png skipped (no rocking runs)")
        logs[point] = _log(path)
    plt = _plt()
    fig, axes = plt.subplots(2, 1, figsize=(7, 3.6), sharex=True)
    for point, label, color in runs:
        log = logs[point]
        keep = [i for i, t in enumerate(log["t"]) if 20.0 <= t <= 21.0]
        t = [log["t"][i] for i in keep]
        axes[0].plot(t, [log["roll"][i] * DEG for i in keep], color=color, lw=0.9, label=label)
        axes[1].plot(t, [log["mm_mx_B"][i] for i in keep], color=color, lw=0.9)
    axes[0].set_ylabel("roll [deg]")
    axes[1].set_ylabel("map's roll\nmoment [N m]")
    axes[1].set_xlabel("t [s]")
    axes[0].legend(fontsize=7, loc="upper right")
    axes[0].set_title("trot in place, front legs x2: the pitch map's forces and the roll", fontsize=10)
    for ax in axes:
        ax.grid(alpha=0.3)
    _save(fig, os.path.join(folder, "rocking.png"))
    plt.close(fig)


def walking_lean(data, folder):
    """The unloaded trot's lean against speed, for each fix of docs/WALKING.md."""
    path = os.path.join(data, "walking.csv")
    if not os.path.isfile(path):
        return print("figures: walking_lean.png skipped (no snapshot)")
    from results import WALK_FIXES  # noqa: E402
    df = pd.read_csv(path, low_memory=False)
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 3.8))
    for name, label in WALK_FIXES:
        rows = df[df["name"] == name].sort_values("grid.locomotion.command.vx_mps")
        ax.plot(rows["grid.locomotion.command.vx_mps"], rows["steady.mean_pitch_deg"], "o-", label=label)
    ax.set_xlabel("commanded forward speed [m/s]")
    ax.set_ylabel("mean pitch [deg], + nose-down")
    ax.set_title("Unloaded trot: lean against speed", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    _save(fig, os.path.join(folder, "walking_lean.png"))
    plt.close(fig)


def robot_views(folder):
    """The loaded robot trotting in place, from the side and from the front (the renderer,
    under xvfb-run)."""
    import shutil
    import subprocess
    import tempfile
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    cli = os.environ.get("CHEETAH_MMC_CLI", os.path.join(root, "build", "bin", "cheetah-mmc"))
    if not (os.path.isfile(cli) and shutil.which("xvfb-run")):
        return print("figures: robot.png skipped (no built cheetah-mmc or no xvfb-run)")
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(8, 3))
    with tempfile.TemporaryDirectory() as tmp:
        for ax, camera in zip(axes, ("side", "front")):
            subprocess.run(["xvfb-run", "-a", cli, "render", os.path.join(root, "experiments", "trot_in_place.yaml"),
                            "--set", "duration_s=3", "--set", "log.metrics_start_s=1", "--set",
                            "load.front_leg_mass_scale=2", "--snapshot", "2.5", "--camera", camera, "--width", "400",
                            "--height", "300", "--out", os.path.join(tmp, camera)], check=True,
                           capture_output=True)
            ax.imshow(plt.imread(os.path.join(tmp, camera, "snapshot_2.5s.png")))
            ax.set_title(f"{camera}, t = 2.5 s", fontsize=9)
            ax.axis("off")
    fig.suptitle("trotting in place, front legs x2, MPC-WBIC alone (nose 3 deg down)", fontsize=10)
    _save(fig, os.path.join(folder, "robot.png"))


def draw_all(out_root, folder):
    data = os.path.join(os.path.dirname(folder), "data")
    robot_views(folder)
    learning_seeds(out_root, folder)
    onoff_attitude(out_root, folder)
    rocking(out_root, folder)
    every_method(data, folder)
    walking_lean(data, folder)
