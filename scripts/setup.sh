#!/usr/bin/env bash
# Sets Shoal up on a fresh Debian/Ubuntu machine: the system packages that headless WebGL needs
# (installed when run as root, else the exact apt-get line is printed), the npm workspaces, and
# the build (GLSL chunks → @shoal/shaders, TypeScript → dist/).
set -euo pipefail
cd "$(dirname "$0")/.."

# xvfb + xauth: a virtual X display for headless-gl; libgl1-mesa-dri, libgl1, libegl1: Mesa's
# software rasteriser (llvmpipe) behind it; g++, make, python3: node-gyp builds headless-gl;
# chromium: the browser tests (the demo, and the Godot web export).
packages=(xvfb xauth libgl1-mesa-dri libgl1 libegl1 g++ make python3 chromium)
missing=()
for package in "${packages[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if ((${#missing[@]})); then
  if [ "$(id -u)" -eq 0 ]; then
    echo "setup: installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing system packages. Run this as root, then run setup again:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi

npm ci --no-audit --no-fund
npm run build
echo "setup: done"
