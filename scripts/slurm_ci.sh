#!/usr/bin/env bash
# The cluster engine on a real Slurm: starts a single-node cluster here (as root), runs the
# four-point sweep experiments/sweeps/quick.yaml through sbatch --wait and on the local
# engine, checks that their aggregated tables are equal, and stops the daemons it started.
# usage: slurm_ci.sh   (CHEETAH_MMC_CLI names the binary; exits 77, skipped, if not root)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ $(id -u) -ne 0 ]]; then echo "slurm_ci.sh: needs root to start the daemons; skipped"; exit 77; fi
spec="$root/experiments/sweeps/quick.yaml"
work=$(mktemp -d)
eval "$(bash "$root/scripts/slurm_cluster.sh" start)"
trap 'bash "$root/scripts/slurm_cluster.sh" stop "$MMC_SLURM_DIR"; rm -rf "$work"' EXIT

/usr/bin/python3 "$root/scripts/sweep.py" run "$spec" --engine slurm --wait --out "$work/slurm"
/usr/bin/python3 "$root/scripts/sweep.py" run "$spec" --engine local --out "$work/local" > /dev/null
if ! diff "$work/local/_sweep/quick/results.csv" "$work/slurm/_sweep/quick/results.csv"; then
  echo "FAIL: the Slurm sweep's table differs from the local one's"; exit 1
fi
tasks=$(ls "$work/slurm/_sweep/quick/slurm" | grep -c '\.out$')
echo "Slurm ran $tasks array tasks; results.csv equals the local engine's"
