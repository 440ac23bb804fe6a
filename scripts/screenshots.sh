#!/usr/bin/env bash
# Screenshots of the editor and of live training for docs/screenshots/, taken with rlpr-lab's
# own automation flags (gui --screenshot/--frames/--seconds) in a virtual X server (Xvfb).
# RLPR_LAB=path/to/rlpr-lab uses an existing binary; otherwise the release preset is built.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v xvfb-run >/dev/null || { echo "screenshots: xvfb-run is missing (apt-get install xvfb xauth)"; exit 1; }
BIN=${RLPR_LAB:-}
if [ -z "$BIN" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release --target rlpr-lab
  BIN=./build/release/rlpr-lab
fi
OUT=docs/screenshots
mkdir -p "$OUT"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

shot() {  # shot NAME ARGS...: one window, 1280x800, written to $OUT/NAME.png
  local name=$1
  shift
  xvfb-run -a -s "-screen 0 1280x800x24" "$BIN" gui "$@" --captures "$TMP" \
    --screenshot "$OUT/$name.png"
}

# The editor on the default map, and the same map with validation problems (no goal, a wall
# through the start region) listed in the Problems panel and marked on the map.
shot editor maps/office.json --frames 30
python3 - "$TMP/broken.json" <<'PY'
import json, sys
m = json.load(open("maps/office.json"))
m["name"] = "office-broken"
m["goals"] = []
m["starts"] = [{"polygon": [[1.0, 1.0], [3.5, 1.0], [3.5, 3.0], [1.0, 3.0]]}]
m["walls"].append({"a": [0.5, 2.0], "b": [3.0, 2.0], "color": 0})
open(sys.argv[1], "w").write(json.dumps(m, indent=2))
PY
shot problems "$TMP/broken.json" --panel problems --frames 30

# The classroom presets: le-RLPR explained (the observation panel), live training with the
# Q field, and TSTC against plain le-RLPR side by side, each after some training.
shot le-rlpr-explained --preset le-rlpr-explained --frames 60
shot live-training --preset q-field --seconds 45
shot tstc-vs-plain --preset tstc-vs-plain --seconds 45
# Lecture mode at 1920x1080 (docs/lecture.md), one shot per step of the lecture plan; the
# presets are keys of lecture mode.
lecture() {  # lecture NAME ARGS...: lecture mode, 1920x1080, written to $OUT/NAME.png
  local name=$1
  shift
  xvfb-run -a -s "-screen 0 1920x1080x24" "$BIN" gui --lecture --size 1920x1080 "$@" \
    --captures "$TMP" --screenshot "$OUT/$name.png"
}
lecture lecture-1-grid-world --preset grid-world --train --seconds 3
lecture lecture-2-step-by-step --preset robot-step-by-step --seconds 12
lecture lecture-3-le-rlpr-explained --preset le-rlpr-explained --frames 60
lecture lecture-4-le-rlpr-vs-metric --preset le-rlpr-vs-metric --seconds 45
lecture lecture-5-tstc-vs-plain --preset tstc-vs-plain --seconds 45
lecture lecture-6-q-field --preset q-field --seconds 45

# The recorded comparisons of docs/lecture.md, from short runs: the last frame of each video.
last_frame() {  # last_frame VIDEO NAME: the video's last frame as $OUT/NAME.png
  ffmpeg -loglevel error -y -sseof -0.1 -i "$1" -update 1 -frames:v 1 "$OUT/$2.png"
}
"$BIN" train --map maps/office.json --episodes 3000 --seed 1 --quiet --out "$TMP/lerlpr"
"$BIN" train --map maps/office.json --repr metric --episodes 3000 --seed 1 --quiet --out "$TMP/metric"
"$BIN" video --run "$TMP/lerlpr" --versus "$TMP/metric" --seconds 10 --size 1920x1080 --scale 1.5 \
  --quiet --out "$TMP/versus.mp4"
last_frame "$TMP/versus.mp4" lecture-4-video
# Transfer (step 6): a run learned on the office, continued on the modified office against
# learning there from nothing, live (key 8) and recorded.
"$BIN" train --map maps/office.json --episodes 10000 --seed 1 --quiet --out "$TMP/source"
lecture lecture-6-transfer --from "$TMP/source" --preset transfer --seconds 45
"$BIN" train --from "$TMP/source" --init table --map maps/office-modified.json --episodes 3000 \
  --quiet --out "$TMP/relearn"
"$BIN" train --map maps/office-modified.json --repr metric --episodes 3000 --quiet \
  --out "$TMP/metric-modified"
"$BIN" video --run "$TMP/relearn" --versus "$TMP/metric-modified" --seconds 10 \
  --size 1920x1080 --scale 1.5 --quiet --out "$TMP/transfer.mp4"
last_frame "$TMP/transfer.mp4" lecture-6-transfer-video
echo "screenshots written to $OUT/"
ls -l "$OUT"
