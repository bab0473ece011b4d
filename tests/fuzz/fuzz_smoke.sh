#!/bin/sh
# ctest fuzz_smoke (label "fuzz"): deploy/fuzz.sh 30 in a separate clang build dir; opt-in, see CMakeLists.txt.
if [ "${DRAGFLEET_FUZZ_SMOKE:-0}" != 1 ]; then
  echo "fuzz_smoke: skipped; set DRAGFLEET_FUZZ_SMOKE=1 to run it (builds $2 with clang + sanitizers, ~10 min)"
  exit 77
fi
exec "$1" 30 "$2"
