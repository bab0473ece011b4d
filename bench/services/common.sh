# Shared by the service benchmarks: start a dragfleetd on a loopback ephemeral port with a fresh database.
# Needs DRAGFLEET_BUILD_DIR (default: build) with dragfleetd built in Release, or DRAGFLEETD naming the binary.
set -euo pipefail
build_dir="${DRAGFLEET_BUILD_DIR:-build}"
dragfleetd="${DRAGFLEETD:-$build_dir/services/daemon/dragfleetd}"  # DRAGFLEETD: another binary (a baseline build)
[ -x "$dragfleetd" ] || { echo "bench: $dragfleetd not built (cmake --build $build_dir --target dragfleetd)" >&2; exit 1; }
work="$(mktemp -d /tmp/dragfleet_bench.XXXXXX)"
daemon_pid=""
cleanup() {
  if [ -n "$daemon_pid" ]; then kill "$daemon_pid" 2>/dev/null || true; wait "$daemon_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# start_daemon [extra dragfleetd flags...]: sets $port and $token (operator).
start_daemon() {
  token="$("$dragfleetd" token create --db "$work/bench.db" --role operator --name bench 2>/dev/null)"
  "$dragfleetd" --db "$work/bench.db" --listen 127.0.0.1:0 --port-file "$work/port" --log-level warn "$@" \
    2>"$work/daemon.log" &
  daemon_pid=$!
  for _ in $(seq 1 200); do [ -s "$work/port" ] && break; sleep 0.05; done
  port="$(cat "$work/port")"
  export DRAGFLEET_BENCH_URL="http://127.0.0.1:$port" DRAGFLEET_BENCH_TOKEN="$token"
}
