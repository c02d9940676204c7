#!/usr/bin/env bash
# Installs the Debian packages swarmform needs. Idempotent and quiet when everything is present;
# waits for the dpkg lock (another process may hold it).
set -euo pipefail
packages=(
  build-essential cmake ccache pkg-config
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev libccd-dev libeigen3-dev liboctomap-dev libassimp-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libcairo2-dev libpng-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  ompl-demos python3 python3-scipy
  libopenmpi-dev openmpi-bin
  chromium chromium-driver ffmpeg fonts-dejavu-core
  slurm-wlm munge
)
[ "${SWARMFORM_WITH_CLANG:-0}" = 1 ] && packages+=(clang libclang-rt-dev)
missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install_deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq
"${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
