-- wrk script of read_isolation.sh's hammer on GET .../theta-history.
-- THETA_MODE=uncached gives every request another max_points, so that no answer comes from the daemon's cache and
-- each one reads and computes the whole span; cached (the default) asks for the same answer every time.
-- A 503 is honoured as a client should: the thread waits its Retry-After (seconds) before its next request instead of
-- asking again at once (without it the load generator measures how fast the daemon can say 503).
local uncached = os.getenv("THETA_MODE") == "uncached"
local wait_ms = 0
math.randomseed(os.time() + tonumber(tostring({}):sub(8), 16) % 100000)

request = function()
  local path = "/api/v1/fleets/demo/theta-history"
  if uncached then path = path .. "?max_points=" .. math.random(1000, 99999) end
  return wrk.format(nil, path)
end

response = function(status, headers, body)
  if status == 503 then wait_ms = 1000 * (tonumber(headers["Retry-After"]) or 1) end
end

delay = function()
  local d = wait_ms
  wait_ms = 0
  return d
end
