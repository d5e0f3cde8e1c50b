#!/usr/bin/env bash
# The local sweep engine: a sweep stopped midway by Ctrl-C continues without rerunning the
# points that had finished, and ends with the table of a sweep never stopped; a spec that
# gained points runs only those; a bad spec is bad input.
# usage: sweep_test.sh   (CHEETAH_MMC_CLI names the binary)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sweep=("/usr/bin/python3" "$root/scripts/sweep.py")
spec="$root/tests/sweep/resume.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"${sweep[@]}" run "$spec" --out "$work/whole" > /dev/null 2>&1

# one task at a time; Ctrl-C (SIGINT to the process group) once the first has finished
setsid "${sweep[@]}" run "$spec" --out "$work/stopped" --jobs 1 > "$work/first.txt" 2>&1 &
pid=$!
joblog="$work/stopped/_sweep/resume/joblog.stage0"
for _ in $(seq 600); do
  [[ -f $joblog && $(wc -l < "$joblog") -ge 2 ]] && break
  sleep 0.05
done
kill -INT -- "-$pid"
wait "$pid" || true
finished=$(find "$work/stopped" -name summary.json -exec grep -l '"status": "completed"' {} + | sort)
n=$(echo "$finished" | grep -c . || true)
if [[ $n -lt 1 || $n -ge 4 ]]; then
  echo "FAIL: the stop came when $n of 4 points had finished; expected midway"; exit 1
fi
declare -A before
for f in $finished; do before[$f]=$(stat -c "%i %.9Y" "$f"); done

"${sweep[@]}" run "$spec" --out "$work/stopped" --jobs 1 > "$work/second.txt" 2>&1
for f in $finished; do
  if [[ $(stat -c "%i %.9Y" "$f") != "${before[$f]}" ]]; then echo "FAIL: $f was run again"; exit 1; fi
done
reran=$(grep -c ': exit 0' "$work/second.txt" || true)
if [[ $reran -ne $((4 - n)) ]]; then
  echo "FAIL: the resumed sweep ran $reran points; $((4 - n)) were left"; cat "$work/second.txt"; exit 1
fi
if ! diff "$work/whole/_sweep/resume/results.csv" "$work/stopped/_sweep/resume/results.csv"; then
  echo "FAIL: the resumed sweep's table differs from the whole sweep's"; exit 1
fi
# a spec that gained points (here before the old ones, so every task's index moves) runs
# only the new ones
sed -e "s|^scenario: .*|scenario: $root/experiments/trot_in_place.yaml|" \
    -e "s|load.front_leg_mass_scale: \[1, 2\]|load.front_leg_mass_scale: [1.5, 1, 2]|" "$spec" > "$work/grown.yaml"
done_before=$(find "$work/whole" -name summary.json -exec stat -c "%n %i %.9Y" {} + | sort)
"${sweep[@]}" run "$work/grown.yaml" --out "$work/whole" --jobs 1 > "$work/grown.txt" 2>&1 ||
  { echo "FAIL: the grown sweep failed"; cat "$work/grown.txt"; exit 1; }
grown=$(grep -c ': exit 0' "$work/grown.txt" || true)
if [[ $grown -ne 2 ]] || ! grep -q 'front_leg_mass_scale=1.5' "$work/grown.txt"; then
  echo "FAIL: the grown sweep ran $grown points, not the 2 new ones"; cat "$work/grown.txt"; exit 1
fi
if [[ $(find "$work/whole" -name summary.json -exec stat -c "%n %i %.9Y" {} + | sort | grep -vF "scale=1.5_") != "$done_before" ]]; then
  echo "FAIL: the grown sweep ran a finished point again"; exit 1
fi
# a task waits for a run of it that outlived its task (the run holds FOLDER.lock)
first="$work/locked/front_leg_mass_scale=1_enabled=false/seed_1"
mkdir -p "$(dirname "$first")"
flock "$first.lock" sleep 2 &
holder=$!
sleep 0.2
start=$(date +%s%N)
"${sweep[@]}" task "$spec" 0 --out "$work/locked" > /dev/null
waited_ms=$(( ($(date +%s%N) - start) / 1000000 ))
wait "$holder"
if (( waited_ms < 1700 )); then
  echo "FAIL: the task ended $waited_ms ms after it began, under a lock held 1.8 s more"; exit 1
fi

# a task whose overrides changed is no longer done
sed -e "s|duration_s=8|duration_s=7|" "$work/grown.yaml" > "$work/changed.yaml"
listed=$("${sweep[@]}" list "$work/grown.yaml" --out "$work/whole" | grep -c $'\tdone$' || true)
changed=$("${sweep[@]}" list "$work/changed.yaml" --out "$work/whole" | grep -c $'\tdone$' || true)
if [[ $listed -ne 6 || $changed -ne 0 ]]; then
  echo "FAIL: $listed of 6 tasks listed as done, and $changed after their overrides changed (expected 0)"; exit 1
fi

# a bad spec is an error naming the file and the field, with exit code 2
bad_spec() {  # bad_spec NAME BODY EXPECTED: the spec NAME.yaml holding BODY gives EXPECTED
  printf '%s' "$2" > "$work/$1.yaml"
  set +e
  "${sweep[@]}" list "$work/$1.yaml" > "$work/$1.txt" 2>&1
  local code=$?
  set -e
  if [[ $code -ne 2 ]] || ! grep -qF "error: $work/$1.yaml: $3" "$work/$1.txt"; then
    echo "FAIL: the spec $1 gave exit $code and: $(cat "$work/$1.txt")"; exit 1
  fi
}
scenario="scenario: $root/experiments/trot_in_place.yaml"
bad_spec empty_axis "$(printf 'name: bad\n%s\ngrid:\n  load.front_leg_mass_scale: []\n' "$scenario")" \
  "field 'grid.load.front_leg_mass_scale' must be a non-empty list"
bad_spec table_absolute "$(printf 'name: bad\n%s\ntable_absolute: yes please\n' "$scenario")" \
  "field 'table_absolute' must be true or false"

# a cut is taken against the base point of the same grid combination, over its seeds
/usr/bin/python3 - "$root/scripts" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from sweeplib.aggregation import cuts
rows = [{"name": "mpc", "grid.load": "1", "m": 2.0}, {"name": "mpc", "grid.load": "2", "m": -4.0},
        {"name": "mpc", "grid.load": "2", "m": -6.0}, {"name": "map", "grid.load": "1", "m": -0.5},
        {"name": "map", "grid.load": "2", "m": 1.0}, {"name": "map", "grid.load": "2", "m": None}]
got = [r["m"] for r in cuts(rows, "mpc", ["m"], "spec", "plots[0]")]
assert got == [75.0, 80.0, None], got
PY

echo "stopped after $n of 4 points; the resumed sweep ran the other $reran; tables equal"
