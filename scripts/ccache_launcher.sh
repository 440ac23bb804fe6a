# Sourced by the build scripts (scripts/fuzz.sh, scripts/ci/*.sh): `launcher` holds CMake's
# compiler-launcher flags for ccache when it is installed, else nothing.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  # The test programs use precompiled headers (cmake/rlpr.cmake), which ccache caches only so.
  export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros}"
fi
