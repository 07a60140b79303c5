#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need (idempotent; needs root or sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbullet-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev googletest libbenchmark-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "installing: ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
