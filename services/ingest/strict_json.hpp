#pragma once
// The one strict JSON reader of every JSON entry point of dragfleetd (request bodies, JSON state vectors, the
// service's own stored columns): nlohmann's SAX parser with three guards in front of the consumer of its events:
//
//  - a nesting limit (objects and arrays, JsonLimits::max_depth): a body nested 50 000 levels deep is refused
//    while it is read, before any recursive code (dump, validation, destruction) sees it;
//  - unique object keys: {"a": 1, "a": 2} is refused (RFC 8259 leaves the meaning open; nlohmann keeps the last
//    value, which silently drops what the client sent first);
//  - errors in the service's words, with where (byte, line, column, JSON pointer): never the library's text
//    ("[json.exception.parse_error.101] ...").
//
// Pure: text in, events or a DOM out, or a JsonInputError.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "astro/core/errors.hpp"

namespace dragfleet::ingest {

struct JsonLimits {
  /// Deepest nesting of objects and arrays accepted; the API's documents need fewer than 10 levels.
  std::size_t max_depth = 64;
};

class JsonInputError : public ParseError {
 public:
  enum class Kind {
    kSyntax,        //!< not JSON text
    kTooDeep,       //!< nested deeper than JsonLimits::max_depth
    kDuplicateKey,  //!< a key given twice in one object
    kNumberRange,   //!< a number literal beyond the range of a double (1e999)
  };
  JsonInputError(Kind kind, const std::string& message, std::size_t byte, std::size_t line, std::size_t column,
                 std::string pointer);
  Kind kind() const { return kind_; }
  /// Byte offset of the error (0-based); for kTooDeep and kDuplicateKey, 0 (the events carry no position).
  std::size_t byte() const { return byte_; }
  std::size_t line() const { return line_; }      //!< 1-based; 0 when unknown
  std::size_t column() const { return column_; }  //!< 1-based; 0 when unknown
  /// JSON pointer of the offending value or key ("" = the document; for kSyntax, "").
  const std::string& pointer() const { return pointer_; }

 private:
  Kind kind_;
  std::size_t byte_, line_, column_;
  std::string pointer_;
};

/// Reads `text`, forwarding every event to `consumer` (which may throw to stop). Throws JsonInputError.
void parse_json_events(std::string_view text, nlohmann::json_sax<nlohmann::json>& consumer,
                       const JsonLimits& limits = {});

/// Reads `text` into a DOM. Throws JsonInputError.
nlohmann::json parse_json_strict(std::string_view text, const JsonLimits& limits = {});

/// One segment of a JSON pointer: "/" + key with RFC 6901 escaping ("b/c" -> "/b~1c", "~" -> "/~0").
std::string json_pointer_segment(std::string_view key);

}  // namespace dragfleet::ingest
