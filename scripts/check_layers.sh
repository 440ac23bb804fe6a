#!/usr/bin/env bash
# Layer check (docs/architecture.md): base/ includes the standard library only; rl/ includes no
# simulator, GL, GUI or engine header; engine/ includes no ImGui, rl/ or app/ header; Box2D stays
# out of engine headers; no GL call outside engine/render; no rename or fsync outside engine/io.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0
report() { echo "layer check: $1"; echo "$2"; status=1; }
hits=$(grep -rnE '#include *"' base 2>/dev/null | grep -v '#include *"base/')
[ -n "$hits" ] && report "base/ must depend on the standard library only" "$hits"
hits=$(grep -rnE '#include *<(box2d|GL/|EGL/|GLFW/|imgui|Eigen|nlohmann|CLI|png|libav)' base 2>/dev/null)
[ -n "$hits" ] && report "base/ must depend on the standard library only" "$hits"
hits=$(grep -rnE '#include *[<"](box2d|GL/|EGL/|GLFW/|imgui|backends/|engine/|app/)' rl 2>/dev/null)
[ -n "$hits" ] && report "rl/ must depend on std and Eigen only" "$hits"
hits=$(grep -rnE '#include *[<"](imgui|backends/imgui|rl/|app/)' engine 2>/dev/null)
[ -n "$hits" ] && report "engine/ must not include ImGui, rl/ or app/" "$hits"
hits=$(grep -rnE '#include *[<"]box2d' engine --include='*.h' 2>/dev/null)
[ -n "$hits" ] && report "Box2D types must not appear in engine headers" "$hits"
hits=$(grep -rnE '#include *[<"](imgui|backends/|GLFW/)' app/lab app/cli 2>/dev/null)
[ -n "$hits" ] && report "app/lab and app/cli must not include ImGui or GLFW (only app/gui)" "$hits"
# Every GL call lives in engine/render; app/ talks to the renderer (and ImGui to its own OpenGL
# backend, whose calls are ImGui_ImplOpenGL3_*, not gl*).
hits=$(grep -rnE '#include *[<"](GL/|GLES|EGL/)|\bgl[A-Z][A-Za-z0-9_]*\(' app 2>/dev/null)
[ -n "$hits" ] && report "GL calls and GL headers belong in engine/render, not app/" "$hits"
hits=$(grep -rlE '#include *"engine/render/gl_util.h"' --include='*.h' --include='*.cpp' . 2>/dev/null |
  grep -vE '^\./(engine/render|build)/')
[ -n "$hits" ] && report "engine/render/gl_util.h is internal to engine/render" "$hits"
# One implementation of durable writes: renames into place and fsyncs live in engine/io
# (docs/architecture.md); every other writer calls engine/io/atomic_file.h.
hits=$(grep -rnE '(\brename|\bfsync|\bfdatasync)\(' base rl engine app --include='*.cpp' --include='*.h' \
  2>/dev/null | grep -v '^engine/io/')
[ -n "$hits" ] && report "rename( and fsync( belong in engine/io only" "$hits"
[ $status -eq 0 ] && echo "layer check: ok"
exit $status
