#!/bin/bash
# Remake the pictures of the README and docs/ (docs/img/*.png) from real runs: `make docs-figures` (~7 min on 2 cores;
# docs/img/readiness_navfom_image_noise.png is the readiness_image_noise.png of the NavFoM readiness study, ~30 min).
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
$N study experiments/studies/cross_embodiment_navfom.yaml --serial --out $OUT/sn --quiet > /dev/null
cp $OUT/sn/cross_embodiment_navfom-[0-9a-f]*/paths.png $IMG/cross_embodiment_navfom_paths.png
.venv/bin/python -m lab.report.camera_tiles experiments/driving_highway.yaml $IMG/driving_cameras.png
CAM='{height: 0.6, pitch_deg: -10, hfov_deg: 90}'
FOUR="robot.cameras=[$(for a in 0 90 180 270; do printf '{azimuth_deg: %s, %s},' $a "${CAM:1:-1}"; done)]"
$N run experiments/quickstart.yaml --episodes 1 --video --out $OUT/v --quiet --set "${FOUR/,]/]}" > /dev/null
.venv/bin/python -m lab.results.video $OUT/v/quickstart-*/episodes/00000_camera.mp4 $IMG/video_wheeled_4cam.png 0.55
rm -rf "$OUT"
ls -la $IMG
