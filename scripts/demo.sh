#!/usr/bin/env bash
# Sets up, builds and runs the demo scenario; results land in out/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
"$root/build/bin/cheetah-mmc" run "$root/experiments/stand_up.yaml" --out "$root/out/demo" "$@"
