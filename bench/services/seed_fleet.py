"""Seeds a running dragfleetd (DRAGFLEET_BENCH_URL, DRAGFLEET_BENCH_TOKEN: operator) with one phasing fleet "demo":
SATS satellites on a circular 500-km orbit, one state every STEP_S seconds over DAYS days up to now, and CYCLES
cycles of the daemon's runner (the test double when started with --test-double-runners).
    python3 bench/services/seed_fleet.py [sats] [days] [step_s] [cycles]"""
import datetime, http.client, json, math, os, sys, time

sats, days, step_s, cycles = (int(a) for a in (sys.argv[1:] + ["20", "10", "1800", "10"][len(sys.argv) - 1:]))
host, port = os.environ["DRAGFLEET_BENCH_URL"].removeprefix("http://").split(":")
headers = {"Authorization": "Bearer " + os.environ["DRAGFLEET_BENCH_TOKEN"], "Content-Type": "application/json"}
conn = http.client.HTTPConnection(host, int(port))


def call(method, target, body=None):
    conn.request(method, target, body=None if body is None else json.dumps(body), headers=headers)
    r = conn.getresponse()
    data = r.read()
    assert r.status // 100 == 2, (target, r.status, data[:300])
    return json.loads(data)


R_KM = 6878.137                         # 500 km circular
V_KM_S = math.sqrt(398600.4418 / R_KM)  # circular speed
N_RAD_S = V_KM_S / R_KM
call("POST", "/api/v1/fleets", {"name": "demo", "method": "phasing"})
for k in range(sats):
    call("PUT", f"/api/v1/fleets/demo/satellites/s{k:02d}", {"mass_kg": 5, "bc_low_kg_m2": 50, "bc_high_kg_m2": 15})
end = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0) - datetime.timedelta(minutes=5)
n = days * 86400 // step_s
states = []
for j in range(n):
    t = end - datetime.timedelta(seconds=(n - 1 - j) * step_s)
    for k in range(sats):
        u = N_RAD_S * (n - 1 - j) * -step_s + 0.01 * k  # satellites 0.57 deg apart along track
        states.append({"satellite": f"s{k:02d}", "epoch": t.strftime("%Y-%m-%dT%H:%M:%S.000Z"),
                       "r_km": [R_KM * math.cos(u), R_KM * math.sin(u), 0.0],
                       "v_km_s": [-V_KM_S * math.sin(u), V_KM_S * math.cos(u), 0.0]})
    if len(states) >= 5000 or j == n - 1:
        call("POST", "/api/v1/ephemerides", {"fleet": "demo", "frame": "GCRF", "states": states})
        states = []
for _ in range(cycles):
    job = call("POST", "/api/v1/fleets/demo/cycles", {})["job_id"]
    while call("GET", f"/api/v1/jobs/{job}")["status"] in ("queued", "running"):
        time.sleep(0.02)
commands = len(call("GET", "/api/v1/fleets/demo/commands")["commands"])
print(f"seeded: {sats} satellites, {n * sats} states over {days} days, {cycles} plan versions, "
      f"{commands} commands in force over the next 2 days")
