#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install every package stride uses, configure, build.
#   ./setup.sh            (as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")"

# The one list of Debian packages the project uses (see docs/dependencies.md for why each).
PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev            # linear algebra
  nlohmann-json3-dev       # scene / corridor / trace JSON
  libcli11-dev             # command line
  libompl-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev   # RRT* seed path (OMPL links these)
  coinor-libipopt-dev      # reference NLP solver (MVIE reference, MPC reference)
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev   # exact predicates, Boolean operations
  libgtest-dev             # tests
  libmujoco-dev libqhull-dev   # MuJoCo 2.2 (its CMake config names qhull's include folder)
  libosmesa6-dev           # headless OpenGL (software rendering)
  libegl-dev libegl-mesa0  # headless OpenGL through EGL: a GPU's driver, else Mesa's software device (--gl)
  libpng-dev               # PNG output
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev   # MP4 (H.264) output
  libplplot-dev            # Fig. 4 bar chart (stride bench corridor --png)
  libglfw3-dev libimgui-dev   # stride gui: window and input (GLFW), panels (Dear ImGui 1.86 + its GLFW/OpenGL3 backends)
  xvfb xauth               # stride gui under a virtual X display (xvfb-run) for the GUI tests
  xdotool                  # real mouse and key events for the GUI test Gui.RealMouseAndKeysEditTheScene
  parallel                 # GNU parallel: the sharded-bench test runs the shards of `stride bench push` with it
  python3-dev pybind11-dev python3-pybind11   # the Python module `stride` (python/, docs/python.md)
  python3-numpy python3-pytest python3-matplotlib   # its arrays, its tests (through ctest), the examples' figures
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
