#!/usr/bin/python3
"""Why an unloaded trot leaned nose-down with speed: each candidate cause switched on its own.

usage: walking_study.py [OUT_ROOT]   (default out/walking_study)

Runs experiments/walk_1mps.yaml (unloaded, 12 s, the last 8 s measured) at several speeds
for the controller variants below, and writes the tables and docs/walking_lean.png into
docs/WALKING.md between its generated-table markers. Every run is deterministic.
"""
import csv
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(ROOT, "build", "bin", "cheetah-mmc")
SCENARIO = os.path.join(ROOT, "experiments", "walk_1mps.yaml")
DOC = os.path.join(ROOT, "docs", "WALKING.md")
SPEEDS = [0.0, 0.5, 1.0, 1.5, 2.0]

OLD = ["locomotion.mpc.lever_arms=held", "locomotion.leg.stance_damping=zero"]
# the two causes found, separately and together (the last is the default stack)
FIXES = [
    ("before: lever arms held, stance feet damped to zero velocity", OLD),
    ("stance feet damped to their expected velocity only",
     ["locomotion.mpc.lever_arms=held"]),
    ("predicted lever arms only", ["locomotion.leg.stance_damping=zero"]),
    ("no stance damping, lever arms held",
     ["locomotion.mpc.lever_arms=held", "locomotion.leg.kd_stance_cartesian=0"]),
    ("after: predicted lever arms, damping to the expected velocity (default)", []),
    ("after, MPC-only mode (no WBIC)", ["locomotion.mode=mpc_only"]),
]
# other candidates, one at a time, at 1 m/s, on the stack before and after the fix
CANDIDATES = [
    ("none", []),
    ("legs at half mass, known to the controller (swing-leg dynamics)",
     ["load.front_leg_mass_scale=0.5", "load.rear_leg_mass_scale=0.5", "controller_knows_load=true"]),
    ("WBIC base-task weight x100 (w_base 10)", ["locomotion.wbic.w_base=10"]),
    ("WBIC force-relaxation weight /100 (w_force 0.01)", ["locomotion.wbic.w_force=0.01"]),
    ("no Raibert velocity feedback (k_v 0)", ["locomotion.swing.k_v=0"]),
    ("nominal footholds under the first joint (hip_outward 0)", ["locomotion.swing.hip_outward_m=0"]),
    ("swing apex 0.10 m", ["locomotion.swing.height_m=0.10"]),
    ("gait period 0.40 s", ["locomotion.gait_period_s=0.4"]),
    ("MPC horizon 5 steps", ["locomotion.mpc.horizon=5"]),
    ("MPC horizon 16 steps", ["locomotion.mpc.horizon=16"]),
    ("ground friction 2.0 (no slip)", ["terrain.friction=2.0"]),
    ("ideal motors (no torque-speed limit)", ["actuator.enabled=false"]),
    ("MPC roll/pitch weights 10", ["locomotion.mpc.weights=[10,10,10,2,2,50,0,0,0.3,0.2,0.2,0.1]"]),
]


def run(out, name, speed, overrides):
    folder = os.path.join(out, name, f"v{speed:.1f}")
    cmd = [CLI, "run", SCENARIO, "--out", folder, "--set", f"locomotion.command.vx_mps={speed}"]
    for o in overrides:
        cmd += ["--set", o]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    start = summary.get("steady", {}).get("from_s", 4.0)
    planned = measured = 0.0
    n = 0
    with open(os.path.join(folder, "log.csv")) as f:
        for row in csv.DictReader(f):
            if float(row["t"]) >= start:
                planned += float(row["mpc_my_B"])
                measured += float(row["ground_my_B"])
                n += 1
    steady = summary.get("steady", {})
    return {
        "status": summary["status"],
        "pitch": steady.get("mean_pitch_deg", float("nan")),
        "vx": steady.get("mean_vx_mps", float("nan")),
        "planned": planned / max(n, 1),
        "measured": measured / max(n, 1),
    }


def cell(r, speed):
    if r["status"] != "completed":
        return "fell"
    tracked = "" if speed == 0 or abs(r["vx"] / speed - 1) <= 0.05 else f" (vx {r['vx']:.2f})"
    return f"{r['pitch']:.2f}{tracked}"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "out", "walking_study")
    jobs = {}
    with ThreadPoolExecutor(max_workers=os.cpu_count()) as pool:
        for i, (_, ov) in enumerate(FIXES):
            for v in SPEEDS:
                jobs[("fix", i, v)] = pool.submit(run, out, f"fix{i}", v, ov)
        for i, (_, ov) in enumerate(CANDIDATES):
            for stack, base in (("before", OLD), ("after", [])):
                jobs[(stack, i, 1.0)] = pool.submit(run, out, f"cand{i}_{stack}", 1.0, base + ov)
        res = {k: f.result() for k, f in jobs.items()}

    lines = ["Mean pitch [deg, + nose-down] of the unloaded trot, last 8 s of 12 "
             "(speed shown where it misses the command by more than 5%):", "",
             "| controller | " + " | ".join(f"{v:g} m/s" for v in SPEEDS) + " |",
             "|---|" + "---|" * len(SPEEDS)]
    for i, (label, _) in enumerate(FIXES):
        lines.append(f"| {label} | " + " | ".join(cell(res[('fix', i, v)], v) for v in SPEEDS) + " |")
    lines += ["", "The MPC's planned pitch moment about its COM and the ground's actual moment about "
              "the robot's COM [N m, in B, mean], at 1 m/s:", "",
              "| controller | planned | actual | mean pitch [deg] |", "|---|---|---|---|"]
    for i, (label, _) in enumerate(FIXES):
        r = res[("fix", i, 1.0)]
        lines.append(f"| {label} | {r['planned']:.2f} | {r['measured']:.2f} | {r['pitch']:.2f} |")
    lines += ["", "Other candidates, one at a time at 1 m/s: mean pitch [deg] on the stack before "
              "and after the fix:", "", "| candidate | before | after |", "|---|---|---|"]
    for i, (label, _) in enumerate(CANDIDATES):
        lines.append(f"| {label} | {cell(res[('before', i, 1.0)], 1.0)} | {cell(res[('after', i, 1.0)], 1.0)} |")
    lines += ["", f"Generated by `python3 scripts/walking_study.py` ({len(res)} runs)."]
    table = "\n".join(lines)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.8))
    for i, (label, _) in enumerate(FIXES):
        ax.plot(SPEEDS, [res[("fix", i, v)]["pitch"] for v in SPEEDS], "o-", label=label)
    ax.set_xlabel("commanded forward speed [m/s]")
    ax.set_ylabel("mean pitch [deg], + nose-down")
    ax.set_title("Unloaded trot: lean against speed")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "docs", "walking_lean.png"), dpi=110)

    with open(DOC) as f:
        doc = f.read()
    begin, end = "<!-- generated:begin -->", "<!-- generated:end -->"
    head, rest = doc.split(begin)
    _, tail = rest.split(end)
    tmp = DOC + ".tmp"
    with open(tmp, "w") as f:
        f.write(head + begin + "\n" + table + "\n" + end + tail)
    os.replace(tmp, DOC)
    print(table)


if __name__ == "__main__":
    main()
