#!/usr/bin/env bash
# Installs the build into a fresh prefix and runs the installed binary from another
# folder: it must find its models and experiments without the source tree, and so must
# the installed Python module.
# usage: install_test.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
cd "$work"
"$prefix/bin/cheetah-mmc" run "$prefix/share/cheetah-mmc/experiments/stand_up.yaml" \
  --set duration_s=3 --set log.metrics_start_s=2 --out out > run.txt
grep -q '"status": "completed"' out/summary.json
test -s out/log.csv
# the shipped robot is the installed copy, not the source tree's
grep -q "$prefix/share/cheetah-mmc/models/mini_cheetah/mini_cheetah.xml" out/robot.resolved.yaml
# the installed Python module finds the same data, from its place among Python's packages
if compgen -G "$prefix/lib/python3*/dist-packages/cheetah_mmc*.so" > /dev/null; then
  PYTHONPATH=$(echo "$prefix"/lib/python3*/dist-packages) /usr/bin/python3 -c \
    "import cheetah_mmc; assert cheetah_mmc.data_dir() == '$prefix/share/cheetah-mmc', cheetah_mmc.data_dir()"
  test -s "$prefix"/lib/python3*/dist-packages/cheetah_mmc.pyi
fi
echo "installed binary ran from $work"
