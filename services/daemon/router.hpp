#pragma once
// Routes: method + path pattern ("/api/v1/fleets/{fleet}/satellites/{sat}") + required access -> handler.
// A path that matches a pattern under another method gives 405 with an Allow header; no match gives 404.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "services/daemon/auth.hpp"
#include "services/daemon/http_message.hpp"

namespace dragfleet::service {

struct RequestContext {
  const HttpRequest& request;
  std::string path;
  std::map<std::string, std::string> params;  //!< from the pattern's {names}
  std::map<std::string, std::string> query;
  std::optional<Principal> principal;
  std::string route;  //!< the matched pattern (metrics label)

  const std::string& param(const std::string& name) const { return params.at(name); }
  std::optional<std::string> query_value(const std::string& name) const;
};

using Handler = std::function<HttpResponse(RequestContext&)>;

/// Where the service runs a handler: kLight on the HTTP I/O thread that read the request (a few indexed rows or a
/// cached answer), kHeavy on the worker pool (many rows, computation, large bodies), refused with 503 when its
/// queue is full.
enum class Cost { kLight, kHeavy };

struct Route {
  std::string method;
  std::string pattern;
  Access access = Access::kRead;
  Handler handler;
  Cost cost = Cost::kLight;
  std::vector<std::string> segments;  //!< pattern split at '/'
};

class Router {
 public:
  void add(std::string method, std::string pattern, Access access, Handler handler, Cost cost = Cost::kLight);

  struct Match {
    const Route* route = nullptr;
    std::map<std::string, std::string> params;
    std::vector<std::string> allowed;  //!< methods of the patterns that matched the path
  };
  Match match(const std::string& method, const std::string& path) const;
  const std::vector<Route>& routes() const { return routes_; }

 private:
  std::vector<Route> routes_;
};

}  // namespace dragfleet::service
