#!/usr/bin/env bash
# Installs every Debian 12 package that rigscope's build, tests and headless renders need, and
# recovers Dear ImGui's backend sources when the image drops /usr/share/doc.
# Usage: scripts/setup.sh [BUILD_DIR]   (default: build)
# Idempotent: packages already present are left alone, and apt is only asked when something
# is missing. Must run as root (or through sudo) on Debian 12.
set -euo pipefail
build_dir=${1:-build}
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libassimp-dev assimp-utils assimp-testmodels libglm-dev
  libimgui-dev libstb-dev python3-glad
  libcli11-dev nlohmann-json3-dev libeigen3-dev libembree-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri libgl-dev
  clang-14 libclang-rt-14-dev clang-format-14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Minimal images exclude /usr/share/doc from installs (dpkg path-exclude), which drops the ImGui
# GLFW/OpenGL3 backend sources; third_party/CMakeLists.txt then finds them here.
backends=/usr/share/doc/libimgui-dev/examples/backends
if [ ! -f "$backends/imgui_impl_glfw.cpp" ] || [ ! -f "$backends/imgui_impl_opengl3.cpp" ]; then
  dest="$build_dir/imgui-backends"
  if [ ! -f "$dest$backends/imgui_impl_glfw.cpp" ]; then
    echo "setup: recovering the ImGui backend sources into $dest" >&2
    mkdir -p "$dest"
    tmp=$(mktemp -d)
    chmod 755 "$tmp"  # apt-get download drops privileges to _apt
    (cd "$tmp" && apt-get download libimgui-dev >/dev/null)
    dpkg-deb -x "$tmp"/libimgui-dev_*.deb "$dest"
    rm -rf "$tmp"
  fi
fi
