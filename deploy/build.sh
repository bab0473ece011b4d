#!/usr/bin/env bash
# Configures and builds dragfleet (Release) into ${DRAGFLEET_BUILD_DIR:-build}. Installs dependencies first.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
build_dir="${DRAGFLEET_BUILD_DIR:-build}"
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); export CCACHE_BASEDIR="$PWD"; fi
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@"
# The build also builds the web front end (npm ci of web/package-lock.json into $build_dir/web, then vite).
cmake --build "$build_dir" -j "$(nproc)"
