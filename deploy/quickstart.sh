#!/usr/bin/env bash
# The main job: installs dependencies, builds dragfleet, shows the CLI on the bundled examples, then starts the
# service (dragfleetd on the embedded SQLite database var/dragfleet.db) and loads a demo fleet fed by the
# simulator: `dragfleet simulate --scenario smoke --against` posts the simulated OD of four satellites, runs the
# daemon's daily phasing cycles and flies the commands it downloads from it. At the end it prints the URLs of the
# API (OpenAPI document), the dashboard and the tokens, the operator's daily flow (post OD, run a cycle, download
# and acknowledge commands) as curl lines, and keeps the daemon running until Ctrl-C.
#   --no-wait   leave dragfleetd running in the background instead (PID in var/dragfleetd.pid; the last lines say
#               how to stop it) and exit.
# A daemon an earlier --no-wait run left running is stopped first (it holds the port and the database). If a step
# fails, the daemon this run started is stopped and the script says so.
set -euo pipefail
cd "$(dirname "$0")/.."
wait_for_ctrl_c=1
case "${1:-}" in
  "") ;;
  --no-wait) wait_for_ctrl_c=0 ;;
  *) echo "usage: $0 [--no-wait]" >&2; exit 2 ;;
esac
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
pid_file="var/dragfleetd.pid"
port_file="var/dragfleetd.port"
log_file="var/dragfleetd.log"

# The daemon of an earlier `quickstart.sh --no-wait` (its PID file names a live dragfleetd): stop it.
if [ -s "$pid_file" ]; then
  old_pid="$(cat "$pid_file")"
  if kill -0 "$old_pid" 2>/dev/null &&
    { tr '\0' '\n' 2>/dev/null <"/proc/$old_pid/cmdline" | head -n 1 | grep -q 'dragfleetd$'; } 2>/dev/null; then
    echo "   stopping the dragfleetd of an earlier quickstart (PID $old_pid)"
    kill "$old_pid"
    for _ in $(seq 1 100); do kill -0 "$old_pid" 2>/dev/null || break; sleep 0.1; done
  fi
  rm -f "$pid_file"
fi

operator_token="$("$daemon" token create --db "$db" --role operator 2>/dev/null)"
viewer_token="$("$daemon" token create --db "$db" --role viewer 2>/dev/null)"
rm -f "$port_file"
# nohup: with --no-wait the daemon outlives this script and the terminal it was started from.
nohup "$daemon" --db "$db" --listen "127.0.0.1:$port" --port-file "$port_file" >"$log_file" 2>&1 &
daemon_pid=$!
echo "$daemon_pid" >"$pid_file"
keep_running=0
on_exit() {
  local status=$?
  if [ "$keep_running" = 1 ]; then return; fi
  kill "$daemon_pid" 2>/dev/null || true  # (Ctrl-C may have stopped it already: it stops cleanly on SIGINT too)
  wait "$daemon_pid" 2>/dev/null || true
  rm -f "$pid_file"
  if [ "$status" != 0 ]; then
    echo "quickstart failed (exit status $status): dragfleetd (PID $daemon_pid) is stopped; its log is $log_file" >&2
  else
    echo "dragfleetd (PID $daemon_pid) stopped."
  fi
}
trap on_exit EXIT

for _ in $(seq 1 100); do
  [ -s "$port_file" ] && break
  if ! kill -0 "$daemon_pid" 2>/dev/null; then
    echo "dragfleetd exited during start-up (is port $port in use? DRAGFLEET_PORT picks another); $log_file:" >&2
    tail -n 20 "$log_file" >&2
    exit 1
  fi
  sleep 0.1
done
if [ ! -s "$port_file" ]; then
  echo "dragfleetd did not start listening within 10 s; $log_file:" >&2
  tail -n 20 "$log_file" >&2
  exit 1
fi
port="$(cat "$port_file")"
url="http://127.0.0.1:$port"
curl -fsS "$url/healthz" >/dev/null

fleet="demo-$(date -u +%Y%m%dT%H%M%S)"
echo "== demo fleet '$fleet': 40 days of the smoke scenario closed through the daemon (about a minute)"
"$cli" simulate --scenario smoke --against "$url" --token "$operator_token" --fleet "$fleet" \
  --out "$build_dir/quickstart-demo" >/dev/null
op="Authorization: Bearer $operator_token"
json="Content-Type: application/json"
echo
echo "dragfleetd is running at $url (PID $daemon_pid; log: $log_file, database: $db)"
echo "  API:            $url/api/v1/openapi.json   (OpenAPI 3; the same document is docs/openapi.json)"
echo "  operator token: $operator_token"
echo "  viewer token:   $viewer_token"
echo "  dashboard:      $url/   (paste the viewer token when asked)"
echo "  simulation:     $build_dir/quickstart-demo/summary.json and report.html"
echo
echo "Viewing the demo fleet (viewer token):"
echo "  commands:  curl -H 'Authorization: Bearer $viewer_token' '$url/api/v1/fleets/$fleet/commands?from=2016-07-30T00:00:00Z&to=2016-08-02T00:00:00Z'"
echo "  plans:     curl -H 'Authorization: Bearer $viewer_token' '$url/api/v1/fleets/$fleet/plans'"
echo "  cycles:    curl -H 'Authorization: Bearer $viewer_token' '$url/api/v1/fleets/$fleet/cycles'"
echo
echo "The operator's daily flow (operator token; satellites sat-01..sat-04; the scheduler runs step 2 by itself"
echo "each day at the fleet's cycle_utc):"
echo "  1. post the day's OD: JSON state vectors in od.json (or CCSDS OEM: -H 'Content-Type: text/plain' --data-binary @od.oem)"
echo "       {\"frame\": \"GCRF\", \"states\": [{\"satellite\": \"sat-01\", \"epoch\": \"2016-07-31T23:00:00Z\", \"r_km\": [x, y, z], \"v_km_s\": [vx, vy, vz]}, ...]}"
echo "     curl -H '$op' -H '$json' --data-binary @od.json '$url/api/v1/ephemerides?fleet=$fleet'"
echo "  2. run the day's cycle (cycle_epoch defaults to now; not before the plan in force, and the OD must be younger"
echo "     than the fleet's od_max_age_s), then follow its job until it has succeeded (or failed, with the reason):"
echo "     curl -H '$op' -H '$json' -d '{\"cycle_epoch\": \"2016-08-01T00:00:00Z\"}' '$url/api/v1/fleets/$fleet/cycles'"
echo "     curl -H '$op' '$url/api/v1/jobs/JOB_ID'"
echo "  3. download the commands in force (JSON, or add &format=csv):"
echo "     curl -H '$op' '$url/api/v1/fleets/$fleet/commands?from=2016-08-01T00:00:00Z&to=2016-08-03T00:00:00Z'"
echo "  4. acknowledge the commands uploaded to a satellite (their \"id\"s and \"plan_version\" from step 3; an"
echo "     uploader token may do this too):"
echo "     curl -H '$op' -H '$json' -d '{\"satellite\": \"sat-01\", \"command_ids\": [ID, ID]}' '$url/api/v1/fleets/$fleet/commands/PLAN_VERSION/ack'"
echo
if [ "$wait_for_ctrl_c" = 1 ]; then
  echo "Ctrl-C stops the daemon."
  interrupted=0
  trap 'interrupted=1' INT  # (wait returns on the signal; on_exit then stops the daemon and says so)
  status=0
  wait "$daemon_pid" || status=$?
  if [ "$interrupted" = 1 ] || [ "$status" = 0 ]; then  # (status 0: it was stopped by a signal, cleanly)
    echo
    exit 0
  fi
  echo "dragfleetd (PID $daemon_pid) exited by itself with status $status; its log is $log_file" >&2
  exit 1
fi
keep_running=1
echo "dragfleetd keeps running in the background (PID $daemon_pid, PID file $pid_file)."
echo "  stop it:  kill \"\$(cat $pid_file)\""
