"""The paper's in-place result in 20 lines: a motor map learns, on a Mini Cheetah whose
front legs weigh twice what its controller believes, to cancel the nose-down lean; then
the lean is measured with the map and without it."""
import os
import tempfile

import cheetah_mmc as mmc

paper = os.path.join(mmc.data_dir(), "experiments", "paper")
out = tempfile.mkdtemp(prefix="learn_in_place_")
learned = mmc.run(mmc.load_scenario(f"{paper}/learn_in_place.yaml", ["profile=tuned"]), out)
print(f"learned for {learned['end_time_s']:.0f} s; map saved in {out}/map.bin")

pitch = {}
for on in (False, True):
    test = mmc.load_scenario(f"{paper}/test_in_place.yaml", [
        "profile=tuned", f"motor_map.load_file={out}/map.bin", f"motor_map.enabled={str(on).lower()}",
        "motor_map.toggle_times_s=[]", "duration_s=10", "log.metrics_start_s=5"])
    pitch[on] = mmc.Simulation(test).run()["steady"]["mean_pitch_deg"]
    print(f"map {'on ' if on else 'off'}: mean pitch {pitch[on]:+.2f} deg")
print(f"the map cuts the lean by {100 * (1 - abs(pitch[True]) / abs(pitch[False])):.0f} %")
