# Sourced by the build scripts (scripts/fuzz.sh, scripts/ci/*.sh): `launcher` holds CMake's
# compiler-launcher flags for ccache when it is installed, else nothing.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
