#!/usr/bin/env bash
# Heavy reads against the fast routes, side by side in one run: CONNECTIONS keep-alive connections hammer
# GET .../theta-history (wrk -t2) while one connection each measures GET /healthz and GET .../commands (wrk -t1 -c1),
# all three for the same SECONDS on a fleet of 20 satellites with 10 days of half-hourly OD and 10 plan versions
# (test-double runner). Acceptance of issue 25: /healthz and commands p99 < 20 ms under 100 connections.
# Mode "cached" asks for the same theta-history every time (after the first, the daemon's cached answer); mode
# "uncached" gives every request another max_points, so that each one is computed afresh (theta_hammer.lua, which
# also makes the hammer wait Retry-After after a 503, as a client should).
#   DRAGFLEET_BUILD_DIR=build [DRAGFLEETD=/path/to/other/dragfleetd] bench/services/read_isolation.sh [seconds] [connections] [cached|uncached]
# DRAGFLEETD runs another binary (the baseline: a build of an earlier commit). Figures: docs/performance/service.md.
cd "$(dirname "$0")/../.."
source bench/services/common.sh
duration="${1:-20}"
connections="${2:-100}"
mode="${3:-cached}"
case "$mode" in
  cached | uncached) export THETA_MODE="$mode" ;;
  *) echo "bench: mode must be cached or uncached" >&2; exit 2 ;;
esac
command -v wrk >/dev/null 2>&1 || { echo "bench: wrk is missing (deploy/install-deps.sh installs it)" >&2; exit 1; }
start_daemon --test-double-runners
python3 bench/services/seed_fleet.py 20 10 1800 10
base="http://127.0.0.1:$port"
auth="Authorization: Bearer $token"
# wrk's default 2 s timeout would hide the slow answers of the baseline: give each request 10 s.
wrk -t2 -c"$connections" -d"${duration}s" --timeout 10s --latency -H "$auth" -s bench/services/theta_hammer.lua \
  "$base/api/v1/fleets/demo/theta-history" \
  >"$work/theta.txt" &
heavy=$!
sleep 1  # the probes start once the hammer is running
probe_s=$((duration - 2))
wrk -t1 -c1 -d"${probe_s}s" --timeout 10s --latency "$base/healthz" >"$work/healthz.txt" &
h=$!
wrk -t1 -c1 -d"${probe_s}s" --timeout 10s --latency -H "$auth" "$base/api/v1/fleets/demo/commands" >"$work/commands.txt" &
c=$!
wait "$heavy" "$h" "$c"
report() {  # name file
  local p50 p99 rate errors non2xx
  p50="$(awk '$1 == "50%" {print $2}' "$2")"
  p99="$(awk '$1 == "99%" {print $2}' "$2")"
  rate="$(awk '$1 == "Requests/sec:" {print $2}' "$2")"
  errors="$(grep -E "Socket errors" "$2" | sed "s/^ *//" || true)"
  non2xx="$(awk '/Non-2xx/ {print $5}' "$2")"
  printf '%-14s p50 %-9s p99 %-9s %9s req/s  non-2xx %-6s %s\n' "$1" "$p50" "$p99" "$rate" "${non2xx:-0}" "$errors"
}
echo "read isolation ($mode): $connections connections on theta-history for ${duration} s, probes on 1 connection each"
report theta-history "$work/theta.txt"
report healthz "$work/healthz.txt"
report commands "$work/commands.txt"
curl -s "$base/metrics" | grep -E '^dragfleet_http_requests_total\{.*theta-history.*\}' | sed 's/^/  /' || true
