#!/usr/bin/env bash
# Installs every build and test dependency from Debian packages (idempotent; needs root).
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config git libimgui-dev libglfw3-dev libbox2d-dev libeigen3-dev
  libassimp-dev libegl-dev libgl-dev libopengl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev nlohmann-json3-dev libpng-dev
  libstb-dev libssl-dev libgtest-dev libbenchmark-dev libcli11-dev xvfb xauth imagemagick ffmpeg mesa-utils
  fonts-dejavu-core clang-14 libclang-rt-14-dev libc++-14-dev libc++abi-14-dev file dpkg-dev strace)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
