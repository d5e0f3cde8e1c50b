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
print("%-12s %-4s %10s %10s %10s %10s" % ("window [s]", "map", "mean pitch", "roll sd", "roll peak", "RMS att."))
for w in s["windows"]:
    print("%5.1f-%5.1f  %-4s %10.2f %10.2f %10.2f %10.2f" % (w["from_s"], w["to_s"], "on" if w["map_on"] else "off",
          w["mean_pitch_deg"], w["std_roll_deg"], w["peak_abs_roll_deg"], w["rms_attitude_deg"]))
def mean(key, on):
    v = [w[key] for w in s["windows"] if w["map_on"] == on]
    return sum(v) / len(v)
print("(deg; pitch + nose-down; RMS att. = sqrt(mean(roll^2 + pitch^2)))")
print("the map takes the mean pitch from %.2f to %.2f deg and the RMS attitude error from %.2f to %.2f deg"
      % (mean("mean_pitch_deg", False), mean("mean_pitch_deg", True), mean("rms_attitude_deg", False),
         mean("rms_attitude_deg", True)))
PY
if command -v xvfb-run > /dev/null; then
  echo "demo: rendering the test from the side and the front: without the map (4.5 s) and with it (11.5 s) ..."
  for camera in side front; do
    xvfb-run -a -s "-screen 0 1280x1024x24" "$cli" render "$root/experiments/paper/test_in_place.yaml" \
      --set motor_map.load_file="$out/learn/map.bin" --set duration_s=12 --camera "$camera" \
      --snapshot 4.5,11.5 --video "$out/test/$camera.mp4" --out "$out/test/$camera" > "$out/render_$camera.stdout"
  done
fi
echo "figures and runs: $out"
