#!/usr/bin/env bash
# The whole default test suite: installs dependencies, builds, and runs every test labelled "unit" or
# "integration" with ctest. Slow scenario checks carry the label "scenario", the opt-in fuzz smoke run "fuzz" (it needs a second,
# clang + sanitizer build: deploy/fuzz.sh), the 10-minute soak and fault test of dragfleetd "soak" (ctest -L soak).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh -DDRAGFLEET_BUILD_BENCH=ON
build_dir="${DRAGFLEET_BUILD_DIR:-build}"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" -LE "scenario|fuzz|soak" --timeout 900
