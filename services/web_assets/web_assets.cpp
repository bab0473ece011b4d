#include "services/web_assets/web_assets.hpp"

#include <string>

#include "services/web_assets/web_assets_data.hpp"

namespace dragfleet::web {

namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

/// Quoted tag from the asset name's content hash ("assets/dragfleet-0123abcd.js" -> "\"0123abcd\"").
std::string tag_of_name(std::string_view name) {
  const auto dash = name.rfind('-');
  const auto dot = name.rfind('.');
  std::string tag(1, '"');
  if (dash == std::string_view::npos || dot == std::string_view::npos || dot < dash) tag.push_back('0');
  else tag.append(name.data() + dash + 1, dot - dash - 1);
  tag.push_back('"');
  return tag;
}

}  // namespace

std::string_view content_type_of(std::string_view path) {
  if (ends_with(path, ".html")) return "text/html; charset=utf-8";
  if (ends_with(path, ".js")) return "text/javascript; charset=utf-8";
  if (ends_with(path, ".css")) return "text/css; charset=utf-8";
  if (ends_with(path, ".json")) return "application/json";
  if (ends_with(path, ".svg")) return "image/svg+xml";
  if (ends_with(path, ".png")) return "image/png";
  return "application/octet-stream";
}

const std::vector<WebAsset>& web_assets() {
  static const std::string script_tag = tag_of_name(generated::script_name());
  static const std::string style_tag = tag_of_name(generated::style_name());
  static const std::vector<WebAsset> assets = {
      {"index.html", content_type_of("index.html"), generated::page(), generated::page_etag(), false},
      {generated::script_name(), content_type_of(generated::script_name()), generated::script(), script_tag, true},
      {generated::style_name(), content_type_of(generated::style_name()), generated::style(), style_tag, true},
  };
  return assets;
}

const WebAsset* find_web_asset(std::string_view path) {
  if (path.empty()) path = "index.html";
  for (const auto& a : web_assets()) {
    if (a.path == path) return &a;
  }
  return nullptr;
}

bool front_end_built() { return generated::built(); }
std::string_view bundle_script() { return generated::script(); }
std::string_view bundle_style() { return generated::style(); }

}  // namespace dragfleet::web
