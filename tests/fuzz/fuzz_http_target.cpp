// libFuzzer target: the pure HTTP helpers of the daemon (services/daemon/http_message.hpp: split_target,
// media_type) and its router (services/daemon/router.hpp: Router::match over the daemon's real routes). Input:
// "METHOD TARGET\nCONTENT-TYPE" -- or anything; each piece is also fed alone.
#include <cstdlib>
#include <map>
#include <string>
#include "services/daemon/http_message.hpp"
#include "services/daemon/router.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/fuzz/in_process_service.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dragfleet::service;
  static const Router& router = dragfleet::fuzz::FuzzService::instance().service().router();
  const std::string_view text = dragfleet::fuzz::as_text(data, size);
  const std::size_t eol = text.find('\n');
  const std::string_view line = text.substr(0, eol);
  const std::string_view rest = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
  const std::size_t sp = line.find(' ');
  const std::string method(line.substr(0, sp));
  const std::string_view target = sp == std::string_view::npos ? line : line.substr(sp + 1);

  return dragfleet::fuzz::run_expecting_dragfleet_errors([&] {
    std::string path;
    std::map<std::string, std::string> query;
    (void)split_target(text, path, query);
    (void)media_type(text);
    (void)media_type(rest);
    path.clear();
    query.clear();
    if (split_target(target, path, query)) {
      const Router::Match m = router.match(method, path);
      if (m.route != nullptr && m.route->method != method) std::abort();
    }
  });
}
