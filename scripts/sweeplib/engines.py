"""Running a sweep's tasks: one task as a process of its own (resuming a stopped run from
its checkpoint), and the engines that run them all, GNU parallel here and Slurm job arrays
on a cluster, one stage after the other."""
import fcntl
import json
import os
import shlex
import signal
import subprocess
import sys

from sweeplib.aggregation import meta_dir, write_atomically

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# the command line every task and aggregation job runs: scripts/sweep.py
SWEEP = os.path.join(ROOT, "scripts", "sweep.py")


def cli():
    return os.environ.get("CHEETAH_MMC_CLI") or os.path.join(ROOT, "build", "bin", "cheetah-mmc")


def status(folder):
    """The run's summary status, or None: no summary, or a run stopped by a signal."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            st = json.load(f).get("status")
    except (OSError, ValueError):
        return None
    return None if st == "interrupted" else st


def task_args(spec, out, t):
    """The scenario and the overrides of task t's run."""
    args = [t.scenario]
    for key in spec.seed_keys:
        args += ["--set", f"{key}={t.seed}"]
    for o in t.overrides:
        args += ["--set", o.replace("{out}", out).replace("{seed}", str(t.seed))]
    return args


def run_task(spec, out, index):
    """Runs one task's scenario; one whose run was stopped (a Ctrl-C, a cluster's time
    limit) continues from its checkpoint. FOLDER.task records what it runs.

    The run holds FOLDER.lock for as long as it lives, and a task starts only once it has
    the lock: a run whose task was killed (GNU parallel kills a task that outlives a
    Ctrl-C by 375 ms) may still be writing its checkpoint, and a rerun waits for it rather
    than write into the same folder."""
    t = spec.tasks[index]
    folder = os.path.join(out, t.dir)
    os.makedirs(os.path.dirname(folder), exist_ok=True)
    lock = os.open(folder + ".lock", os.O_CREAT | os.O_RDWR, 0o644)
    fcntl.flock(lock, fcntl.LOCK_EX)
    args = [cli(), "run", "--quiet"]
    task = task_args(spec, out, t)
    if os.path.isfile(os.path.join(folder, "checkpoint.bin")) and holds(folder, task):
        args += ["--resume", folder]
    else:
        write_atomically(folder + ".task", json.dumps(task) + "\n")
        args += task[:1] + ["--out", folder] + task[1:]
    # a Ctrl-C or a scheduler's SIGTERM reaches the run too, which then saves its
    # checkpoint and ends: wait for it rather than leave it behind
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, signal.SIG_IGN)
    with open(folder + ".stdout", "w") as log:
        child = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, pass_fds=(lock,),
                                 preexec_fn=lambda: [signal.signal(s, signal.SIG_DFL)
                                                     for s in (signal.SIGINT, signal.SIGTERM)])
        rc = child.wait()
    # a fall or a divergence is a result (exit 1 with a summary); anything else is not
    ok = rc in (0, 1) and status(folder) is not None
    print(f"{t.dir}: exit {rc}" + ("" if ok else f" (see {folder}.stdout)"))
    return 0 if ok else (rc or 1)


def recorded(folder):
    """The scenario and overrides FOLDER.task says the folder's run had; None if unknown."""
    try:
        with open(folder + ".task") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def holds(folder, task):
    """The folder's run is of `task` (task_args) as the spec now states it; a folder with no
    record, from before records were kept, counts as the task's."""
    return recorded(folder) in (None, task)


def done(spec, out, t):
    """The task's folder holds a finished run of the task."""
    folder = os.path.join(out, t.dir)
    return status(folder) is not None and holds(folder, task_args(spec, out, t))



def task_command(spec, out, seeds, index):
    cmd = [sys.executable, SWEEP, "task", spec.path, index, "--out", out]
    return cmd + (["--seeds", str(seeds)] if seeds else [])


def stages(spec):
    out = {}
    for t in spec.tasks:
        out.setdefault(t.stage, []).append(t)
    return [out[k] for k in sorted(out)]


def run_local(spec, out, jobs, seeds):
    """GNU parallel, one stage after the other, with a joblog per stage. As on Slurm, a task
    whose folder holds a summary is not run again: a rerun retries the failed and the new
    tasks, also after the spec gained points (a joblog's sequence numbers would shift)."""
    meta = meta_dir(spec, out)
    failed = 0
    for k, tasks in enumerate(stages(spec)):
        tasks = [t for t in tasks if not done(spec, out, t)]
        if not tasks:
            continue
        cmd = ["parallel", "--will-cite", "--joblog", os.path.join(meta, f"joblog.stage{k}"),
               "--halt", "never"]
        if jobs:
            cmd += ["--jobs", str(jobs)]
        if sys.stderr.isatty():
            cmd.append("--bar")
        cmd += task_command(spec, out, seeds, "{}") + [":::"] + [str(t.index) for t in tasks]
        rc = subprocess.call(cmd, stdout=subprocess.DEVNULL if sys.stderr.isatty() else None)
        if rc:
            failed += rc  # parallel's exit code: the number of tasks that failed
    return failed


def array_ranges(indices):
    """0,1,2,5 -> '0-2,5'"""
    parts, start = [], None
    for i, x in enumerate(indices):
        if start is None:
            start = x
        if i + 1 == len(indices) or indices[i + 1] != x + 1:
            parts.append(f"{start}-{x}" if x > start else f"{x}")
            start = None
    return ",".join(parts)


def run_slurm(spec, out, wait, sbatch_args, seeds):
    """One job array per stage (its task ids are the tasks' indices), each after the one
    before; tasks whose summary.json exists are not submitted again. Without --wait, an
    aggregation job follows the last stage."""
    meta = meta_dir(spec, out)
    logs = os.path.join(meta, "slurm")
    os.makedirs(logs, exist_ok=True)
    job = None
    todo = [[t for t in tasks if not done(spec, out, t)] for tasks in stages(spec)]
    todo = [tasks for tasks in todo if tasks]
    for k, tasks in enumerate(todo):
        wrap = " ".join(shlex.quote(a) for a in task_command(spec, out, seeds, "INDEX"))
        wrap = wrap.replace(" INDEX ", " $SLURM_ARRAY_TASK_ID ")
        cmd = ["sbatch", "--parsable", "--job-name", f"{spec.name}-{k}", "--array",
               array_ranges([t.index for t in tasks]), "--output", os.path.join(logs, "%A_%a.out"),
               "--cpus-per-task", "1"] + sbatch_args
        if job:
            cmd += ["--dependency", f"afterany:{job}"]
        last = k + 1 == len(todo)
        if wait and last:
            cmd.append("--wait")
        cmd += ["--wrap", wrap]
        result = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
        if result.returncode and not (wait and last):
            sys.exit(f"sweep: sbatch failed ({result.returncode})")
        job = result.stdout.strip().split(";")[0] or job
        print(f"stage {k}: {len(tasks)} tasks, job array {job}", file=sys.stderr)
    if job and not wait:
        agg = [sys.executable, SWEEP, "aggregate", spec.path, "--out", out]
        cmd = ["sbatch", "--parsable", "--job-name", f"{spec.name}-aggregate", "--dependency",
               f"afterany:{job}", "--output", os.path.join(logs, "aggregate_%j.out")] + sbatch_args + \
              ["--wrap", " ".join(shlex.quote(a) for a in agg + (["--seeds", str(seeds)] if seeds else []))]
        print("aggregation: job " + subprocess.check_output(cmd, text=True).strip(), file=sys.stderr)
        return 0
    return sum(0 if done(spec, out, t) else 1 for t in spec.tasks)
