#!/usr/bin/env bash
# The main job: installs dependencies, builds dragfleet, shows the CLI on the bundled examples, then starts the
# service (dragfleetd on the embedded SQLite database var/dragfleet.db) and loads a demo fleet fed by the
# simulator: `dragfleet simulate --scenario smoke --against` posts the simulated OD of four satellites, runs the
# daemon's daily phasing cycles and flies the commands it downloads from it. At the end it prints the URLs of the
# commands, plans and dashboard and the tokens to use, and keeps the daemon running until Ctrl-C
# (--no-wait: stop it and exit instead).
set -euo pipefail
cd "$(dirname "$0")/.."
wait_for_ctrl_c=1
[ "${1:-}" = "--no-wait" ] && wait_for_ctrl_c=0
./deploy/build.sh
build_dir="${DRAGFLEET_BUILD_DIR:-build}"
cli="$build_dir/services/dragfleet"
daemon="$build_dir/services/daemon/dragfleetd"

echo "== dragfleet elements of an OD state (2016-10-22, 300 km, i = 82 deg)"
"$cli" elements --epoch 2016-10-22T00:00:00.000Z --r-eci-m 6678137,0,0 --v-eci-m-s 0,1074.6,7649.6
echo "== dragfleet allocate: slots of a 12-satellite fleet (examples/allocate_flock2p.json)"
"$cli" allocate --input examples/allocate_flock2p.json

echo "== dragfleetd: the service on var/dragfleet.db"
mkdir -p var
db="var/dragfleet.db"
port="${DRAGFLEET_PORT:-8080}"
operator_token="$("$daemon" token create --db "$db" --role operator 2>/dev/null)"
viewer_token="$("$daemon" token create --db "$db" --role viewer 2>/dev/null)"
"$daemon" --db "$db" --listen "127.0.0.1:$port" --port-file var/dragfleetd.port >var/dragfleetd.log 2>&1 &
daemon_pid=$!
trap 'kill "$daemon_pid" 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do [ -s var/dragfleetd.port ] && break; sleep 0.1; done
port="$(cat var/dragfleetd.port)"
url="http://127.0.0.1:$port"
curl -fsS "$url/healthz" >/dev/null

fleet="demo-$(date -u +%Y%m%dT%H%M%S)"
echo "== demo fleet '$fleet': 40 days of the smoke scenario closed through the daemon (about a minute)"
"$cli" simulate --scenario smoke --against "$url" --token "$operator_token" --fleet "$fleet" \
  --out "$build_dir/quickstart-demo" >/dev/null
echo
echo "dragfleetd is running at $url (log: var/dragfleetd.log, database: $db)"
echo "  operator token: $operator_token"
echo "  viewer token:   $viewer_token"
echo "  dashboard:      $url/   (paste the viewer token when asked)"
echo "  commands:       curl -H 'Authorization: Bearer $viewer_token' '$url/api/v1/fleets/$fleet/commands?from=2016-07-30T00:00:00Z&to=2016-08-02T00:00:00Z'"
echo "  plans:          curl -H 'Authorization: Bearer $viewer_token' '$url/api/v1/fleets/$fleet/plans'"
echo "  simulation:     $build_dir/quickstart-demo/summary.json and report.html"
if [ "$wait_for_ctrl_c" = 1 ]; then
  echo "Ctrl-C stops the daemon."
  wait "$daemon_pid"
fi
