#!/usr/bin/env bash
# Installs abut's build dependencies from Debian packages when they are missing.
set -euo pipefail
packages=(cmake g++ make ccache libeigen3-dev libboost-dev libboost-math-dev libfmt-dev libspdlog-dev
          nlohmann-json3-dev libgtest-dev libgmock-dev googletest libbenchmark-dev gnuplot-nox
          libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
