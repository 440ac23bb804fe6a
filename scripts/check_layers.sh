#!/usr/bin/env bash
# Layer check (DESIGN.md): rl/ includes no simulator, GL, GUI or engine header; engine/ includes no
# ImGui, rl/ or app/ header; Box2D stays out of engine headers.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0
report() { echo "layer check: $1"; echo "$2"; status=1; }
hits=$(grep -rnE '#include *[<"](box2d|GL/|EGL/|GLFW/|imgui|backends/|engine/|app/)' rl 2>/dev/null)
[ -n "$hits" ] && report "rl/ must depend on std and Eigen only" "$hits"
hits=$(grep -rnE '#include *[<"](imgui|backends/imgui|rl/|app/)' engine 2>/dev/null)
[ -n "$hits" ] && report "engine/ must not include ImGui, rl/ or app/" "$hits"
hits=$(grep -rnE '#include *[<"]box2d' engine --include='*.h' 2>/dev/null)
[ -n "$hits" ] && report "Box2D types must not appear in engine headers" "$hits"
hits=$(grep -rnE '#include *[<"](imgui|backends/|GLFW/)' app/lab app/cli 2>/dev/null)
[ -n "$hits" ] && report "app/lab and app/cli must not include ImGui or GLFW (only app/gui)" "$hits"
[ $status -eq 0 ] && echo "layer check: ok"
exit $status
