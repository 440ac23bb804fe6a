#!/bin/sh
# How short a policy on le-RLPR can be (docs/learning.md): `rlpr-lab observe --aliasing` on the
# shipped offices, seeds 1-10, then a table of mean ± 95 % CI (t, 9 d.f.) over the seeds.
#   bash scripts/aliasing.sh [OUT_DIR]     (default runs/aliasing; finished files are kept)
set -eu
cd "$(dirname "$0")/.."
out=${1:-runs/aliasing}
bin=${RLPR_LAB:-./build/ci/rlpr-lab}
mkdir -p "$out"
for map in office office-modified office-unseen; do
  for seed in 1 2 3 4 5 6 7 8 9 10; do
    f="$out/$map-$seed.json"
    [ -s "$f" ] && continue
    "$bin" observe --map "maps/$map.json" --aliasing --starts 300 --rounds 6 --round-starts 1000 \
      --seed "$seed" --json > "$f.tmp"
    mv "$f.tmp" "$f"
  done
done
python3 - "$out" <<'PY'
import json, math, statistics, sys
T9 = 2.262  # t quantile 0.975, 9 degrees of freedom
def ci(xs, scale=1.0, digits=2):
    xs = [scale * x for x in xs]
    h = T9 * statistics.stdev(xs) / math.sqrt(len(xs))
    return f"{statistics.mean(xs):.{digits}f} ± {h:.{digits}f}"
print("| map | oracle (the same every seed): success, path ratio | imitation on le-RLPR: "
      "success %, collisions %, path ratio | labels equal to their observation's majority, % |")
print("|---|---|---|---|")
for m in ["office", "office-modified", "office-unseen"]:
    runs = [json.load(open(f"{sys.argv[1]}/{m}-{s}.json")) for s in range(1, 11)]
    o, i = runs[0]["oracle"], [r["imitation"] for r in runs]
    print(f"| {m} | {100 * o['success']:.1f} %, {o['path_ratio']:.2f} "
          f"| {ci([x['success'] for x in i], 100, 1)}, {ci([x['collisions'] for x in i], 100, 1)}, "
          f"{ci([x['path_ratio'] for x in i])} | {ci([r['agreement'] for r in runs], 100, 1)} |")
PY
