-- wrk script of read_isolation.sh's "uncached" mode: every request asks theta-history for another max_points, so
-- that no answer comes from the daemon's cache and each one reads and computes the whole span.
math.randomseed(os.time() + tonumber(tostring({}):sub(8), 16) % 100000)
request = function()
  return wrk.format(nil, "/api/v1/fleets/demo/theta-history?max_points=" .. math.random(1000, 99999))
end
