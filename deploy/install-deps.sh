#!/usr/bin/env bash
# Installs dragfleet's build and run dependencies from Debian 12 packages. Idempotent: packages already present
# are left alone, so re-running costs one dpkg query. Needs root (or sudo). wrk is the HTTP load generator of
# bench/services.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev libboost-dev libboost-system-dev libboost-program-options-dev
  nlohmann-json3-dev libspdlog-dev libfmt-dev libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  coinor-libipopt-dev libtomlplusplus-dev libssl-dev
  curl ca-certificates wrk
  chromium chromium-driver fonts-dejavu-core
)
# The web front end (web/) is built with Node.js >= 18 and npm (its packages come from npm ci during the build,
# pinned by web/package-lock.json). Debian 12's nodejs is 18.x; a Node.js already installed otherwise (with its own
# npm) is kept, since Debian's npm package would conflict with it.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
