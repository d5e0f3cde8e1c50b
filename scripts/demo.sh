#!/usr/bin/env bash
# The headline demo: sets up and builds, then the motor map learns for 60 s (simulated)
# on the Mini Cheetah trotting in place with its front legs' mass doubled, is deployed as
# a static map at 10 kHz with on/off switching, and the figures and a summary are
# written to out/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
cli="$root/build/bin/cheetah-mmc"
out="$root/out/demo"
rm -rf "$out"
mkdir -p "$out"
echo "demo: learning for 60 s in place, front legs x2 ..."
"$cli" run "$root/experiments/paper/learn_in_place.yaml" --set duration_s=62 \
  --set log.metrics_start_s=50 --out "$out/learn" > "$out/learn.stdout"
echo "demo: testing the map at 10 kHz, switched on at 5 s and 17 s, off at 12 s and 24 s ..."
"$cli" run "$root/experiments/paper/test_in_place.yaml" \
  --set motor_map.load_file="$out/learn/map.bin" --out "$out/test" > "$out/test.stdout"
/usr/bin/python3 "$root/scripts/plot_run.py" "$out/learn" "$out/test"
/usr/bin/python3 - "$out/test/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("%-12s %-7s %s" % ("window [s]", "map", "mean pitch [deg] (+ nose-down)"))
for w in s["windows"]:
    print("%5.1f-%5.1f  %-7s %6.2f" % (w["from_s"], w["to_s"], "on" if w["map_on"] else "off",
                                      w["mean_pitch_deg"]))
off = [w["mean_pitch_deg"] for w in s["windows"] if not w["map_on"]]
on = [w["mean_pitch_deg"] for w in s["windows"] if w["map_on"]]
print("the map cuts the mean pitch error from %.2f to %.2f deg" % (sum(off) / len(off), sum(on) / len(on)))
PY
if command -v xvfb-run > /dev/null; then
  echo "demo: rendering the test, side view: snapshots without (4.5 s) and with the map (11.5 s) ..."
  xvfb-run -a -s "-screen 0 1280x1024x24" "$cli" render "$root/experiments/paper/test_in_place.yaml" \
    --set motor_map.load_file="$out/learn/map.bin" --set duration_s=12 --camera side \
    --snapshot 4.5,11.5 --video "$out/test/side.mp4" --out "$out/test" > "$out/render.stdout"
fi
echo "figures and runs: $out"
