#!/usr/bin/env bash
# The soak test (not in CI): experiments/soak/soak.yaml, 30 simulated minutes of trotting
# with never-ending learning and load changes. Samples the run's resident memory
# (/proc/PID/status, VmRSS) once a second and reports the first sample after the run has
# started logging, the last one before it ends, the growth between them, and the range of
# the map's learned outputs. usage: soak.sh [OUT_DIR] [--set key=value]...
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out=${1:-$root/out/soak}
shift || true
rm -rf "$out"
"${CHEETAH_MMC_CLI:-$root/build/bin/cheetah-mmc}" run "$root/experiments/soak/soak.yaml" \
  --out "$out" "$@" > "$out.stdout" 2>&1 &
pid=$!
first="" last=""
while kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2> /dev/null || true)
  if [[ -n $rss && -f $out/log.csv.tmp ]]; then
    [[ -z $first ]] && first=$rss
    last=$rss
  fi
  sleep 1
done
wait "$pid" || { echo "soak: the run failed; see $out.stdout"; exit 1; }
python3 - "$out" "$first" "$last" <<'PY'
import csv, json, sys
out, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
s = json.load(open(f"{out}/summary.json"))
outs = [float(v) for row in csv.DictReader(open(f"{out}/map_weights.csv"))
        for k, v in row.items() if k.startswith("out_")]
print(f"soak: {s['status']}, {s['end_time_s']:.0f} s simulated in {s['wall_time_s']:.0f} s; "
      f"resident memory {first} kB at the start, {last} kB at the end "
      f"({last - first:+d} kB); map outputs in [{min(outs):.2f}, {max(outs):.2f}] N")
PY
