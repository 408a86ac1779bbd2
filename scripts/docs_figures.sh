#!/bin/bash
# Remake the pictures of the README and docs/ (docs/img/*.png) from real runs: `make docs-figures` (~5 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
N=.venv/bin/navlab
OUT=$(mktemp -d)
IMG=docs/img
mkdir -p $IMG
$N run experiments/quickstart.yaml --episodes 1 --out $OUT/q --quiet > /dev/null
cp $OUT/q/quickstart-*/episodes/00000_topdown.png $IMG/quickstart_topdown.png
$N run experiments/uav_pointnav_outdoor.yaml --episodes 1 --out $OUT/u --quiet > /dev/null
cp $OUT/u/*/episodes/00000_topdown.png $IMG/uav_outdoor_topdown.png
$N study experiments/studies/cross_embodiment.yaml --quick --serial --out $OUT/s --quiet > /dev/null
cp $OUT/s/cross_embodiment-[0-9a-f]*/paths.png $IMG/cross_embodiment_paths.png
cp $OUT/s/cross_embodiment-[0-9a-f]*/tracking_error.png $IMG/cross_embodiment_tracking.png
.venv/bin/python -m lab.report.camera_tiles experiments/driving_highway.yaml $IMG/driving_cameras.png
rm -rf "$OUT"
ls -la $IMG
