#!/usr/bin/env bash
# Installs what the SSFSRVM workbench needs from Debian 12's packages (only what is missing),
# then configures and builds the release preset. Idempotent: a second run installs nothing.
#   scripts/setup.sh            set up and build
#   PRESET=debug scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libassimp-dev zlib1g-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libstb-dev fonts-dejavu-core
  libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev libtbb-dev
  libgtest-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  ffmpeg
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

preset=${PRESET:-release}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
