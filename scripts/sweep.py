#!/usr/bin/python3
"""Sweeps: scenarios over lists and grids of --set overrides and seeds, run on this machine
with GNU parallel or on a Slurm cluster as job arrays, then gathered into one CSV, Markdown
tables and plots. The spec's format is in docs/SWEEPS.md; the spec, the engines and the
aggregation are sweeplib's.

usage:
  sweep.py run SPEC.yaml [--engine local|slurm] [--out DIR] [--seeds N] [--jobs N]
                         [--wait] [--sbatch ARG]...
  sweep.py aggregate SPEC.yaml [--out DIR]
  sweep.py list SPEC.yaml [--out DIR] [--seeds N]
  sweep.py task SPEC.yaml INDEX [--out DIR] [--seeds N]     (what every job runs)

Bad specs exit 2 with the file, the field and what is allowed.
"""
import argparse
import os
import sys

from sweeplib.aggregation import aggregate
from sweeplib.engines import done, run_local, run_slurm, run_task
from sweeplib.spec import SpecError, load_spec


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["run", "aggregate", "list", "task"])
    parser.add_argument("spec")
    parser.add_argument("index", nargs="?", type=int, help="task: the task's index")
    parser.add_argument("--out", help="output folder (default: out/sweeps/<name>)")
    parser.add_argument("--seeds", type=int, help="seeds 1..N instead of the spec's")
    parser.add_argument("--engine", choices=["local", "slurm"], default="local")
    parser.add_argument("--jobs", type=int, help="local: parallel tasks (default: one per core)")
    parser.add_argument("--wait", action="store_true", help="slurm: wait for the arrays, then aggregate here")
    parser.add_argument("--sbatch", action="append", default=[], metavar="ARG",
                        help="slurm: an extra sbatch argument, e.g. --sbatch=--partition=long")
    a = parser.parse_args()
    try:
        spec = load_spec(a.spec, a.seeds)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    out = os.path.abspath(a.out or os.path.join("out", "sweeps", spec.name))
    try:
        if a.command == "list":
            for t in spec.tasks:
                print(f"{t.index}\tstage {t.stage}\t{t.dir}\t{'done' if done(spec, out, t) else 'todo'}")
            return 0
        if a.command == "task":
            if a.index is None or not 0 <= a.index < len(spec.tasks):
                print(f"error: task: INDEX must be in [0, {len(spec.tasks) - 1}]", file=sys.stderr)
                return 2
            return run_task(spec, out, a.index)
        if a.command == "run":
            os.makedirs(out, exist_ok=True)
            if a.engine == "local":
                failed = run_local(spec, out, a.jobs, a.seeds)
            else:
                failed = run_slurm(spec, out, a.wait, a.sbatch, a.seeds)
                if not a.wait:
                    return 0
        rows = aggregate(spec, out)
        bad = sum(r.get("status") == "missing" for r in rows)
        print(f"{len(rows) - bad} of {len(rows)} tasks have results; tables in "
              f"{os.path.join(out, '_sweep', spec.name)}", file=sys.stderr)
        return 1 if bad or (a.command == "run" and failed) else 0
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
