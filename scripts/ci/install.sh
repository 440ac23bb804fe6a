#!/usr/bin/env bash
# Install check: installs the rlpr-lab target to a temporary prefix and packs the .deb, then runs
# the installed program from another folder: `map validate` of the shipped maps and of a map in
# the working folder, a bad RLPR_DATA_DIR, a short `demo`, the .deb's dependencies and contents,
# and every GUI preset under Xvfb (each must start its grid world or its live runs, and raise no
# alert). The installed program must name no path of the tree it was built from.
# By default it installs from build/ci (the ci preset's tree, which scripts/test.sh has built:
# Release, warnings as errors), so CI pays only for the checks: about 25 s CPU and 70 s wall
# (demo, 7 GUI presets of 2 s each under Xvfb) on 2 cores.
# RLPR_INSTALL_FROM_COPY=1 builds the rlpr-lab target alone from a copy of the source tree
# instead and deletes the copy and its build before running anything (ccache when installed:
# with a warm one 83 s wall; without, the build alone is about 1 100 s CPU).
# Usage: bash scripts/ci/install.sh
set -euo pipefail
start=$SECONDS
repo="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d /tmp/rlpr-install.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
src="$tmp/src"
prefix="$tmp/prefix"
elsewhere="$tmp/elsewhere"
mkdir -p "$elsewhere"
fail() {
  echo "install check: FAIL: $*" >&2
  exit 1
}
say() { echo "install check: $* ($((SECONDS - start)) s)"; }

if [ "${RLPR_INSTALL_FROM_COPY:-0}" = 1 ]; then
  # The copy: tracked and untracked-but-not-ignored files (what a checkout holds, no build trees).
  mkdir -p "$src"
  git -C "$repo" ls-files -z --cached --others --exclude-standard |
    (cd "$repo" && xargs -0 stat --printf '%n\0' 2>/dev/null) |
    tar -C "$repo" --null -T - -cf - | tar -C "$src" -xf -
  [ -f "$src/CMakeLists.txt" ] || fail "the source copy has no CMakeLists.txt"
  # The build: the ci preset's flags, so ccache (when there) shares objects with build/ci.
  source "$repo/scripts/ccache_launcher.sh"
  if [ ${#launcher[@]} -gt 0 ]; then export CCACHE_BASEDIR="$src"; fi
  (cd "$src" && cmake --preset ci -DRLPR_BUILD_TESTS=OFF -DRLPR_BUILD_BENCH=OFF \
    "${launcher[@]}" >"$tmp/configure.txt") || fail "configure: $(tail -20 "$tmp/configure.txt")"
  build="$src/build/ci"
  tree="$src"
else
  build="$repo/build/ci"
  tree="$repo"
  [ -f "$build/CMakeCache.txt" ] || fail "$build is not configured: run scripts/test.sh (or cmake --preset ci) first"
fi
build_start=$SECONDS
cmake --build "$build" --target rlpr-lab -j "$(nproc)" >"$tmp/build.txt" 2>&1 ||
  fail "build: $(tail -40 "$tmp/build.txt")"
say "built rlpr-lab in $((SECONDS - build_start)) s"
cmake --install "$build" --prefix "$prefix" >/dev/null
(cd "$build" && cpack -G DEB -B "$tmp/cpack" >"$tmp/cpack.txt" 2>&1) || fail "cpack: $(cat "$tmp/cpack.txt")"
deb="$(ls "$tmp"/cpack/rlpr-lab_*.deb)"
mv "$deb" "$tmp/"
deb="$tmp/$(basename "$deb")"
rm -rf "$tmp/cpack"
[ "$tree" = "$src" ] && rm -rf "$src"
say "installed to $prefix, packed $(basename "$deb")"

bin="$prefix/bin/rlpr-lab"
[ -x "$bin" ] || fail "$bin missing"
# Its data come from the prefix, never from the tree it was built from.
if grep -qF "$tree" "$bin"; then fail "$bin names the build's source tree $tree"; fi
for f in maps/office.json maps/grid6x6.json experiments/claim1.json; do
  [ -f "$prefix/share/rlpr-lab/$f" ] || fail "share/rlpr-lab/$f not installed"
done
cd "$elsewhere"
export XDG_CONFIG_HOME="$tmp/config"  # the GUI's recent files: not the user's

# map validate: a shipped name resolves to the data folder; a file in the working folder wins.
"$bin" map validate maps/office.json maps/office-modified.json >validate.txt 2>&1 ||
  fail "map validate of shipped maps: $(cat validate.txt)"
grep -q 'maps/office.json: ok' validate.txt || fail "map validate said: $(cat validate.txt)"
mkdir maps
printf '{"format": "rlpr-map", "version": 1}\n' >maps/office.json
if "$bin" map validate maps/office.json >local.txt 2>&1; then
  fail "a map in the working folder must win over the shipped one: $(cat local.txt)"
fi
rm -r maps
# A wrong RLPR_DATA_DIR is an error naming it, not a fallback to the installed folder.
if RLPR_DATA_DIR="$tmp/nowhere" "$bin" map validate maps/office.json >env.txt 2>&1; then
  fail "RLPR_DATA_DIR=$tmp/nowhere must be an error"
fi
grep -q "RLPR_DATA_DIR='$tmp/nowhere'" env.txt || fail "the error does not name RLPR_DATA_DIR: $(cat env.txt)"
# The shipped experiments are found from here too.
"$bin" experiment run claim2 --quick --dry-run --out "$tmp/claim2" >dry.txt 2>&1 ||
  fail "experiment run claim2 --dry-run: $(cat dry.txt)"
say "map validate, RLPR_DATA_DIR and experiments ok"

# demo: a short training run from the default (shipped) office, its plots and a short video.
"$bin" demo --episodes 200 --video-episodes 1 --out demo >demo.txt 2>&1 ||
  fail "demo: $(tail -20 demo.txt)"
for f in demo/le-rlpr-tstc/eval.csv demo/curve-success.png demo/greedy-episodes.mp4; do
  [ -s "$f" ] || fail "demo wrote no $f"
done
grep -q "share/rlpr-lab/maps/office.json" demo/le-rlpr-tstc/config.json ||
  fail "demo did not train on the shipped office: $(grep '"map"' demo/le-rlpr-tstc/config.json)"
say "demo ok"

# The .deb: its dependencies (from dpkg-shlibdeps and the runtime drivers) and its program.
dpkg-deb -f "$deb" Depends >deps.txt
for dep in libc6 libstdc++6 libbox2d libglfw3 libavcodec libpng libssl libegl-mesa0 libgl1-mesa-dri; do
  grep -q "$dep" deps.txt || fail "$(basename "$deb") does not depend on $dep: $(cat deps.txt)"
done
dpkg-deb -x "$deb" deb
[ -f deb/usr/share/rlpr-lab/maps/office.json ] || fail "the .deb holds no usr/share/rlpr-lab/maps"
deb/usr/bin/rlpr-lab map validate maps/office.json >/dev/null || fail "the .deb's program finds no maps"
rm -r deb
say "$(basename "$deb") ok: Depends: $(cat deps.txt)"

# Every GUI preset under Xvfb: each starts its grid world or its live runs, and raises no alert.
presets=$("$bin" gui --help | sed -n 's/.*Classroom preset: //p' | tr -d ',')
[ -n "$presets" ] || fail "no presets listed by gui --help"
for p in $presets; do
  xvfb-run -a -s "-screen 0 1280x800x24" "$bin" gui --preset "$p" --frames 30 --seconds 2 \
    --captures "$elsewhere/captures" >"gui-$p.txt" 2>&1 || fail "gui --preset $p: $(cat "gui-$p.txt")"
  if grep -q '^alert' "gui-$p.txt"; then fail "gui --preset $p raised an alert: $(cat "gui-$p.txt")"; fi
  if grep -q '^live run .*: not started' "gui-$p.txt" ||
    ! grep -qE '^(grid world|live run 0: ready)' "gui-$p.txt"; then
    fail "gui --preset $p started nothing: $(cat "gui-$p.txt")"
  fi
  # A run that trains has taken actions (the session runs, not only exists).
  if grep -E '^live run .*: ready, training' "gui-$p.txt" | grep -q ', 0 actions$'; then
    fail "gui --preset $p trains but took no action: $(cat "gui-$p.txt")"
  fi
  echo "  preset $p: $(grep -E '^(grid world|live run)' "gui-$p.txt" | tr '\n' ';')"
done
# The comparison of the book's first claim opens the office with both runs training.
[ "$(grep -c '^live run [01]: ready, training' gui-le-rlpr-vs-metric.txt)" = 2 ] ||
  fail "le-rlpr-vs-metric does not train two runs: $(cat gui-le-rlpr-vs-metric.txt)"
say "ok"
