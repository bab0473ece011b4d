#pragma once
// The dashboard's files, built from web/ at build time and embedded in the binary: dragfleetd serves them from
// memory (no file system access, so no path can reach outside them), and the self-contained report pages inline the
// same bundle. The asset names carry a hash of their content, so a browser may cache them for good; the page itself
// is revalidated with its entity tag.
#include <string_view>
#include <vector>

namespace dragfleet::web {

struct WebAsset {
  std::string_view path;          //!< request path without the leading '/': "index.html", "assets/dragfleet-....js"
  std::string_view content_type;  //!< with charset for text
  std::string_view body;
  std::string_view etag;          //!< quoted entity tag
  bool immutable = false;         //!< content-addressed name: cacheable for good
};

/// Every file the dashboard serves.
const std::vector<WebAsset>& web_assets();

/// The asset at `path` ("index.html" for "" as well), or nullptr. Only exact names match.
const WebAsset* find_web_asset(std::string_view path);

/// False when the build was configured without the front end (-DDRAGFLEET_BUILD_WEB=OFF): the page and the reports
/// then say so instead of drawing charts.
bool front_end_built();

/// The bundle and stylesheet that report pages inline (the same views as the dashboard's).
std::string_view bundle_script();
std::string_view bundle_style();

/// The media type of a file name by its extension ("text/javascript; charset=utf-8" for ".js"), or
/// "application/octet-stream".
std::string_view content_type_of(std::string_view path);

}  // namespace dragfleet::web
