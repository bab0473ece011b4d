// The web assets of a build configured with -DDRAGFLEET_BUILD_WEB=OFF: a page that says the front end was not built
// (the API works as usual), and a script that puts the same sentence into report pages, whose data stay inlined.
#include "services/web_assets/web_assets_data.hpp"

namespace dragfleet::web::generated {

bool built() { return false; }
std::string_view page() {
  return "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>dragfleet</title>"
         "<link rel=\"stylesheet\" href=\"/assets/dragfleet-none.css\"></head><body><main><h1>dragfleet</h1>"
         "<p>This dragfleetd was built without its web front end (-DDRAGFLEET_BUILD_WEB=OFF). The JSON API is "
         "served as usual under /api/v1 (see /api/v1/openapi.json).</p></main></body></html>\n";
}
std::string_view script() {
  return "document.body.insertAdjacentHTML('afterbegin','<p class=\"no-front-end\">This report was written by a "
         "dragfleet built without its web front end (-DDRAGFLEET_BUILD_WEB=OFF): no charts. The data are inlined in "
         "the element #dragfleet-report-data.</p>');\n";
}
std::string_view style() { return "body{font-family:sans-serif;margin:2rem}\n"; }
std::string_view script_name() { return "assets/dragfleet-none.js"; }
std::string_view style_name() { return "assets/dragfleet-none.css"; }
std::string_view page_etag() { return "\"placeholder\""; }

}  // namespace dragfleet::web::generated
