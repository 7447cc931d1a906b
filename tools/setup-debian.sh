#!/bin/sh
# Installs what ccsmooth needs on a fresh Debian 12 machine, then configures
# and builds it in ./build. Run as root (or with sudo available).
set -eu
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y build-essential g++ pkg-config ninja-build python3 python3-pip \
    libosd-dev libtinygltf-dev nlohmann-json3-dev \
    ocl-icd-opencl-dev opencl-headers pocl-opencl-icd clinfo
# Node.js drives the Khronos glTF validator in the tests.
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || $SUDO apt-get install -y nodejs npm
# Meson >= 1.1 (meson.options) from PyPI; Debian 12 ships 1.0.
if ! meson --version 2>/dev/null | awk -F. '{exit !($1 > 1 || ($1 == 1 && $2 >= 1))}'; then
    python3 -m pip install --upgrade 'meson>=1.1' 2>/dev/null \
        || python3 -m pip install --break-system-packages --upgrade 'meson>=1.1'
fi
npm ci --prefix tests/cli --no-audit --no-fund
if [ -d build ]; then meson setup --reconfigure build; else meson setup build; fi
ninja -C build
