// libFuzzer target: the daemon's in-process handler (services/daemon/service.hpp, Service::handle) -- the HTTP
// request parsing proper is Beast's, inside the socket code, so the fuzz input is the body of a request on one of
// a few write routes (chosen by the first byte), over one temporary SQLite database per process.
//
// Service::handle is documented never to throw and to answer a client's mistake with a 4xx: an exception escaping
// it, or a 5xx answer to a body, is reported as a crash (the body and the response are printed).
#include <cstdio>
#include <cstdlib>
#include <string>
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/fuzz/in_process_service.hpp"

namespace {
struct RouteCase {
  const char* method;
  const char* target;
  const char* type;
};
constexpr RouteCase kRoutes[] = {
    {"POST", "/api/v1/fleets", "application/json"},
    {"PATCH", "/api/v1/fleets/f", "application/json"},
    {"PUT", "/api/v1/fleets/f/satellites/c", "application/json"},
    {"PUT", "/api/v1/fleets/f/slots", "application/json"},
    {"POST", "/api/v1/ephemerides", "application/json"},
    {"POST", "/api/v1/ephemerides?on_error=skip", "application/json"},
    {"POST", "/api/v1/ephemerides?fleet=f", "application/ccsds-oem"},
    {"POST", "/api/v1/fleets/f/commands/1/ack", "application/json"},
};
constexpr std::size_t kRouteCount = sizeof(kRoutes) / sizeof(kRoutes[0]);
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  auto& fixture = dragfleet::fuzz::FuzzService::instance();
  const RouteCase& route = kRoutes[data[0] % kRouteCount];
  const std::string body(reinterpret_cast<const char*>(data + 1), size - 1);
  const dragfleet::service::HttpResponse r = fixture.call(route.method, route.target, body, route.type);
  if (r.status >= 500) {
    std::fprintf(stderr, "%s %s answered %d to a request body: %s\n", route.method, route.target, r.status,
                 r.body.c_str());
    std::abort();
  }
  return 0;
}
