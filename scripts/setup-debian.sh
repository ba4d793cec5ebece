#!/usr/bin/env bash
# Installs the Debian packages slamsph needs, only those missing; idempotent, no prompts.
set -euo pipefail
packages=(g++ cmake ninja-build git pkg-config
          libeigen3-dev libhdf5-dev hdf5-tools libgsl-dev
          libgtest-dev libgmock-dev libboost-test-dev libbenchmark-dev
          libtoml11-dev libcli11-dev libfmt-dev gnuplot-nox python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "slamsph: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
