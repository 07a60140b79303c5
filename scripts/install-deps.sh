#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need, or the packages named as
# arguments (idempotent; needs root or sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbullet-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev googletest libbenchmark-dev
  # Python module and its tests, for the system python3; venvs for Gymnasium and
  # `pip install .` (scripts/python-venv.sh, scripts/test-pip.sh)
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-venv python3-pip
  # the pip builds of scripts/test-pip.sh reuse the main build's objects; the training
  # example (examples/ppo_collect_return.py) on Debian's CPU build of PyTorch
  ccache python3-torch
  # renderer, viewer, video and figures: OpenGL/EGL through GLVND and Mesa (llvmpipe),
  # GLFW + Dear ImGui, cairo, libpng, ffmpeg; Xvfb for the viewer's screenshot test, xdotool
  # for its keys in the --drive test
  libgl-dev libopengl-dev libegl-dev libgles-dev libegl1-mesa-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0
  libglfw3-dev libimgui-dev libcairo2-dev libpng-dev ffmpeg xvfb xauth xdotool
  # evaluation: plots with cairo (above); the Slurm sweep test's one-node cluster
  slurmctld slurmd slurm-client munge
)
# Extra packages for one job (e.g. scripts/fuzz.sh asks for clang) come as arguments.
if [ $# -gt 0 ]; then packages=("$@"); fi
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
