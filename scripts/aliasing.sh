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
t9 = 2.262  # t quantile 0.975, 9 degrees of freedom
def ci(xs):
    m = statistics.mean(xs)
    h = t9 * statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else float("nan")
    return f"{m:.2f} ± {h:.2f}"
def pct(xs):
    return ci([100 * x for x in xs]).replace(" ±", " % ±") + " %"
print("| map | oracle: success, path ratio | imitation on le-RLPR: success, collisions, path ratio | labels agreeing with their observation's majority |")
print("|---|---|---|---|")
for m in ["office", "office-modified", "office-unseen"]:
    runs = [json.load(open(f"{sys.argv[1]}/{m}-{s}.json")) for s in range(1, 11)]
    o = [r["oracle"] for r in runs]; i = [r["imitation"] for r in runs]
    print(f"| {m} | {pct([x['success'] for x in o])}, {ci([x['path_ratio'] for x in o])} "
          f"| {pct([x['success'] for x in i])}, {pct([x['collisions'] for x in i])}, "
          f"{ci([x['path_ratio'] for x in i])} | {pct([r['agreement'] for r in runs])} |")
PY
