#!/usr/bin/python3
"""Figures of one run folder (log.csv, summary.json, map_weights.csv) as PNGs in it.

usage: plot_run.py RUN_DIR [RUN_DIR ...]
  pitch.png    pitch and roll (and forward speed when walking) against time, map-on windows shaded
  learning.png the map's reward and the pitch while learning (learn runs)
  kohonen.png  input weights over the visited inputs (Fig. 5), when the map was saved
  outputs.png  the applied f_x and f_z of each leg over the input weights (Fig. 6)
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 57.29577951308232


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def shade_map_on(ax, t, on):
    start = None
    for ti, o in zip(t, on):
        if o and start is None:
            start = ti
        if not o and start is not None:
            ax.axvspan(start, ti, color="tab:green", alpha=0.12, lw=0)
            start = None
    if start is not None:
        ax.axvspan(start, t[-1], color="tab:green", alpha=0.12, lw=0, label="map on")


def plot(run):
    log = read_csv(os.path.join(run, "log.csv"))
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    name = summary.get("scenario", os.path.basename(run))
    t = log["t"]
    walking = max(abs(v) for v in log["vx"]) > 0.2
    rows = 3 if walking else 2
    fig, axes = plt.subplots(rows, 1, figsize=(8, 1.9 * rows + 1), sharex=True, squeeze=False)
    # the plant's load changes (the scenario's load events)
    applied = log.get("load_events", [])
    events = [t[i] for i in range(1, len(applied)) if applied[i] > applied[i - 1]]
    for ax, key, label in ((axes[0][0], "pitch", "pitch [deg] (+ nose-down)"), (axes[1][0], "roll", "roll [deg]")):
        shade_map_on(ax, t, log["mm_on"])
        ax.plot(t, [v * DEG for v in log[key]], lw=0.8, color="tab:blue")
        ax.axhline(0, color="k", lw=0.5)
        for k, te in enumerate(events):
            ax.axvline(te, color="tab:red", ls="--", lw=0.8, label="load event" if k == 0 else None)
        ax.set_ylabel(label)
    if events:
        axes[0][0].legend(loc="best", fontsize=8)
    axes[0][0].set_title(name)
    if walking:
        axes[2][0].plot(t, log["vx"], lw=0.8, color="tab:orange")
        axes[2][0].set_ylabel("forward speed [m/s]")
    axes[-1][0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "pitch.png"), dpi=120)
    plt.close(fig)

    if summary.get("motor_map", {}).get("mode") in ("learn", "never_ending"):
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
        a1.plot(t, log["mm_reward"], lw=0.5, color="tab:purple")
        a1.set_ylabel("reward (eq. 2)")
        a1.set_ylim(-10, 0.5)
        a2.plot(t, [p * DEG for p in log["pitch"]], lw=0.6)
        a2.axhline(0, color="k", lw=0.5)
        a2.set_ylabel("pitch [deg]")
        a2.set_xlabel("time [s]")
        a1.set_title(name + ": learning")
        fig.tight_layout()
        fig.savefig(os.path.join(run, "learning.png"), dpi=120)
        plt.close(fig)

    weights = os.path.join(run, "map_weights.csv")
    if os.path.exists(weights):
        w = read_csv(weights)
        on = [i for i, o in enumerate(log["mm_on"]) if o]
        fig, ax = plt.subplots(figsize=(5.5, 4.5))
        ax.scatter([log["pitch"][i] * DEG for i in on], [log["pitch_rate"][i] * DEG for i in on],
                   s=1, color="0.8", label="visited inputs")
        ax.scatter(w["in_0"], w["in_1"], s=6, color="tab:red", label="input weights")
        ax.set_xlabel("pitch error [deg]")
        ax.set_ylabel("pitch-rate error [deg/s]")
        ax.set_title("Kohonen layer")
        ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(run, "kohonen.png"), dpi=120)
        plt.close(fig)

    applied = os.path.join(run, "map_applied.csv")
    if os.path.exists(applied):
        a = read_csv(applied)
        legs = ["FR", "FL", "HR", "HL"]
        fig, axes = plt.subplots(2, 4, figsize=(13, 6), sharex=True, sharey=True)
        for row, comp in enumerate(["fx", "fz"]):
            top = max(1.0, max(abs(v) for leg in legs for v in a["%s_%s" % (comp, leg)]))
            for col, leg in enumerate(legs):
                ax = axes[row][col]
                sc = ax.scatter(a["in_0"], a["in_1"], c=a["%s_%s" % (comp, leg)], s=8, cmap="coolwarm",
                                vmin=-top, vmax=top)
                ax.set_title("%s: applied %s_%s [N]" % (leg, comp[0], comp[1]))
                if row == 1:
                    ax.set_xlabel("pitch error [deg]")
                if col == 0:
                    ax.set_ylabel("pitch rate [deg/s]")
            fig.colorbar(sc, ax=list(axes[row]), shrink=0.9)
        fig.savefig(os.path.join(run, "outputs.png"), dpi=110)
        plt.close(fig)

if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for run_dir in sys.argv[1:]:
        plot(run_dir)
