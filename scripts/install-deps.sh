#!/usr/bin/env bash
# Installs every Debian 12 package YALTA Studio needs to build, test and run.
# Idempotent: packages already there are left as they are.
set -euo pipefail

packages=(
    build-essential cmake ninja-build git python3
    qt6-base-dev qt6-svg-dev qt6-websockets-dev libgl1-mesa-dev
    libeigen3-dev nlohmann-json3-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    clang libclang-rt-14-dev
    xvfb xauth imagemagick
    dpkg-dev file desktop-file-utils appstream lintian man-db
)

sudo=""
if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
fi

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: every package is already installed"
    exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
