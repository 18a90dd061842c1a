#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a built vnect: installs every Debian and npm package
# the project needs, fetches and verifies the BlazePose models, and builds with CMake.
# Each step checks first and skips what is already done (packages installed, models' SHA-256
# right, npm packages at the lock file's versions, the build up to date by ninja's own check), so
# a second run takes seconds; `./vnect` and `scripts/test.sh` run it before every use.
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
  libcli11-dev nlohmann-json3-dev libspdlog-dev libtinygltf-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liblo-dev liblo-tools libwebsocketpp-dev libasio-dev libboost-dev
  python3-onnx python3-numpy python3-protobuf protobuf-compiler libprotobuf-dev
  opencv-doc ffmpeg
  chromium xvfb xauth x11-utils blender
  curl ca-certificates xz-utils
)

# True when every package is installed (one dpkg query; no root, no network).
debian_packages_installed() {
  local status
  status=$(dpkg-query -W -f='${db:Status-Abbrev}\n' "$@" 2>/dev/null) || return 1
  ! grep -qv '^ii' <<<"${status}"
}

# True when tools/js/node_modules holds every package of the lock file at its locked version.
npm_packages_match_lock() {
  [ -d tools/js/node_modules ] && command -v node >/dev/null && node -e '
    const fs = require("fs");
    const lock = JSON.parse(fs.readFileSync("tools/js/package-lock.json", "utf8"));
    for (const [path, entry] of Object.entries(lock.packages)) {
      if (path === "") continue;
      const installed = JSON.parse(fs.readFileSync(`tools/js/${path}/package.json`, "utf8"));
      if (installed.version !== entry.version) process.exit(1);
    }' 2>/dev/null
}

if debian_packages_installed "${DEBIAN_PACKAGES[@]}" && command -v npm >/dev/null; then
  echo "== Debian packages: all ${#DEBIAN_PACKAGES[@]} installed"
else
  echo "== installing Debian packages (apt-get; a few minutes on a fresh machine)"
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${DEBIAN_PACKAGES[@]}" >/dev/null
  if ! command -v npm >/dev/null; then
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      nodejs npm >/dev/null
  fi
fi

echo "== models"
bash scripts/fetch_models.sh

if [ -f tools/js/package.json ]; then
  if npm_packages_match_lock; then
    echo "== npm packages for the consumer tests: installed at the locked versions"
  else
    echo "== installing npm packages for the consumer tests"
    (cd tools/js && npm ci --no-audit --no-fund --loglevel=error)  # not --silent: it hides npm's errors
  fi
fi

# CMake is configured once; after that ninja re-runs it by itself when a CMakeLists.txt changes,
# and a build that is up to date is ninja's "no work to do".
if [ ! -f "${BUILD_DIR}/build.ninja" ]; then
  echo "== configuring ${BUILD_DIR}"
  cmake -S . -B "${BUILD_DIR}" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
echo "== building in ${BUILD_DIR}"
cmake --build "${BUILD_DIR}" -j "${JOBS}"
echo "== done: ${BUILD_DIR}/apps/vnect/vnect"
