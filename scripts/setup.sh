#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a built vnect: installs every Debian and npm package
# the project needs, fetches and verifies the BlazePose models, and builds with CMake.
# Usage: bash scripts/setup.sh            (env: BUILD_DIR=build, JOBS=2)
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

DEBIAN_PACKAGES=(
  build-essential cmake ninja-build pkg-config clang
  libeigen3-dev libceres-dev libgoogle-glog-dev
  libopencv-dev
  libxnnpack-dev libpthreadpool-dev
  libflatbuffers-dev
  libcli11-dev nlohmann-json3-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liblo-dev liblo-tools libwebsocketpp-dev libasio-dev libboost-dev
  python3-onnx python3-numpy python3-protobuf protobuf-compiler libprotobuf-dev
  opencv-doc ffmpeg
  chromium xvfb x11-utils
  curl ca-certificates xz-utils
)

echo "== installing Debian packages"
$SUDO apt-get update -qq
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  "${DEBIAN_PACKAGES[@]}" >/dev/null
if ! command -v npm >/dev/null; then
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    nodejs npm >/dev/null
fi

echo "== fetching models"
bash scripts/fetch_models.sh

if [ -f tools/js/package.json ]; then
  echo "== installing npm packages for the consumer tests"
  (cd tools/js && npm ci --no-audit --no-fund --silent)
fi

echo "== building in ${BUILD_DIR}"
cmake -S . -B "${BUILD_DIR}" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "${BUILD_DIR}" -j "${JOBS}"
echo "== done: ${BUILD_DIR}/apps/vnect/vnect"
