#include "services/ingest/strict_json.hpp"

#include <algorithm>
#include <unordered_set>
#include <vector>

namespace dragfleet::ingest {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxShownToken = 40;
constexpr std::size_t kMaxPointer = 1000;  // a refused document's pointer, as echoed in a message or the details
constexpr std::size_t kSmallObject = 16;   // keys checked by a linear scan up to this many, then by a hash set

struct TextPosition {
  std::size_t line = 1, column = 1;
};

TextPosition position_of(std::string_view text, std::size_t byte) {
  TextPosition p;
  const std::size_t end = std::min(byte, text.size());
  for (std::size_t k = 0; k < end; ++k) {
    if (text[k] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

std::string in_quotes(const std::string& token) {  // a key or a number literal, shortened
  if (token.size() <= kMaxShownToken) return "'" + token + "'";
  return "'" + token.substr(0, kMaxShownToken) + "...'";
}

std::string shortened(const std::string& pointer) {
  return pointer.size() <= kMaxPointer ? pointer : pointer.substr(0, kMaxPointer) + "...";
}

std::string where_in_text(std::string_view text, std::size_t byte) {
  const TextPosition at = position_of(text, byte);
  return "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) + " (byte " +
         std::to_string(byte) + ")";
}

/// Up to 24 bytes of the text ending at the error, control characters shown as '?'.
std::string context_at(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(byte + 1, text.size());
  const std::size_t begin = end > 24 ? end - 24 : 0;
  std::string out(text.substr(begin, end - begin));
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  }
  return (begin > 0 ? "'..." : "'") + out + "'";
}

bool has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

/// What the parser stopped on, in the service's words. `library` is the parser's own message, read for its
/// classification only (it is never shown: it names the library and its token names).
std::string syntax_problem(std::string_view text, std::size_t byte, const std::string& library) {
  if (has(library, "; expected end of input")) return "unexpected text after the end of the JSON value";
  if (has(library, "invalid string")) {
    if (has(library, "missing closing quote")) return "a string is not closed (missing '\"')";
    if (has(library, "control character")) return "a control character in a string must be escaped (\\u00XX)";
    if (has(library, "surrogate")) return "a \\u escape is an unpaired UTF-16 surrogate";
    if (has(library, "\\u")) return "a \\u escape needs 4 hexadecimal digits";
    if (has(library, "UTF-8")) return "the text is not valid UTF-8";
    if (has(library, "backslash")) return "a backslash starts an unknown escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u)";
    return "a string is malformed";
  }
  if (has(library, "invalid number")) return "a number is malformed";
  if (has(library, "invalid literal")) {
    return "not a JSON value (true, false, null, a number, a \"string\", an object or an array)";
  }
  if (byte >= text.size() || has(library, "unexpected end of input")) {
    return "the text ends before the JSON value is complete";
  }
  const char c = text[byte];
  std::string problem = "unexpected '" + std::string(1, static_cast<unsigned char>(c) < 0x20 ? '?' : c) + "'";
  if (has(library, "; expected ':'")) return problem + ": a ':' must follow an object's key";
  if (has(library, "; expected string literal")) return problem + ": an object's key must be a \"string\"";
  if (has(library, "; expected '}'")) return problem + ": ',' or '}' must follow a member of an object";
  if (has(library, "; expected ']'")) return problem + ": ',' or ']' must follow an element of an array";
  return problem + ": a value (true, false, null, a number, a \"string\", an object or an array) was expected";
}

/// One open object or array while the text is read.
struct Frame {
  bool array = false;
  std::size_t count = 0;                     //!< array: elements begun so far
  std::string key;                           //!< object: the key being read
  std::vector<std::string> keys;             //!< object: the keys seen (small objects)
  std::unordered_set<std::string> key_set;   //!< object: the keys seen, once there are many
};

class Guard final : public nlohmann::json_sax<json> {
 public:
  Guard(std::string_view text, nlohmann::json_sax<json>& inner, const JsonLimits& limits)
      : text_(text), inner_(inner), limits_(limits) {}

  bool null() override {
    value();
    return inner_.null();
  }
  bool boolean(bool v) override {
    value();
    return inner_.boolean(v);
  }
  bool number_integer(number_integer_t v) override {
    value();
    return inner_.number_integer(v);
  }
  bool number_unsigned(number_unsigned_t v) override {
    value();
    return inner_.number_unsigned(v);
  }
  bool number_float(number_float_t v, const string_t& s) override {
    value();
    return inner_.number_float(v, s);
  }
  bool string(string_t& v) override {
    value();
    return inner_.string(v);
  }
  bool binary(binary_t& v) override {
    value();
    return inner_.binary(v);
  }
  bool start_object(std::size_t n) override {
    value();
    open(false);
    return inner_.start_object(n);
  }
  bool key(string_t& k) override {
    Frame& f = frames_[depth_ - 1];
    if (seen(f, k)) {
      const std::string at = shortened(pointer(depth_ - 1) + json_pointer_segment(k));
      throw JsonInputError(JsonInputError::Kind::kDuplicateKey,
                           "duplicate key " + in_quotes(k) + " at " + at + ": a key may appear only once in an object",
                           0, 0, 0, at);
    }
    f.key = k;
    return inner_.key(k);
  }
  bool end_object() override {
    --depth_;
    return inner_.end_object();
  }
  bool start_array(std::size_t n) override {
    value();
    open(true);
    return inner_.start_array(n);
  }
  bool end_array() override {
    --depth_;
    return inner_.end_array();
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& e) override {
    // position counts the characters read, the offending one included.
    const std::size_t byte = std::min(position > 0 ? position - 1 : 0, text_.size());
    const TextPosition at = position_of(text_, byte);
    if (e.id == 406) {  // out_of_range.406: a number literal beyond double range
      const std::string ptr = shortened(pending_pointer());
      throw JsonInputError(JsonInputError::Kind::kNumberRange,
                           where_in_text(text_, byte) + ": the number " + in_quotes(last_token) +
                               (ptr.empty() ? "" : " at " + ptr) + " is beyond the range of a double",
                           byte, at.line, at.column, ptr);
    }
    throw JsonInputError(JsonInputError::Kind::kSyntax,
                         where_in_text(text_, byte) + ": " + syntax_problem(text_, byte, e.what()) + ", near " +
                             context_at(text_, byte),
                         byte, at.line, at.column, "");
  }

 private:
  // A value begins: in an array, it is the next element.
  void value() {
    if (depth_ > 0 && frames_[depth_ - 1].array) ++frames_[depth_ - 1].count;
  }
  void open(bool array) {
    if (depth_ >= limits_.max_depth) {
      const std::string at = shortened(pointer(depth_));
      throw JsonInputError(JsonInputError::Kind::kTooDeep,
                           "the document nests objects and arrays deeper than " + std::to_string(limits_.max_depth) +
                               " levels" + (at.empty() ? "" : " (at " + at + ")"),
                           0, 0, 0, at);
    }
    if (frames_.size() == depth_) frames_.emplace_back();
    Frame& f = frames_[depth_++];
    f.array = array;
    f.count = 0;
    f.key.clear();
    f.keys.clear();
    f.key_set.clear();
  }
  static bool seen(Frame& f, const std::string& k) {
    if (f.key_set.empty()) {
      if (std::find(f.keys.begin(), f.keys.end(), k) != f.keys.end()) return true;
      if (f.keys.size() < kSmallObject) {
        f.keys.push_back(k);
        return false;
      }
      f.key_set.insert(f.keys.begin(), f.keys.end());
    }
    return !f.key_set.insert(k).second;
  }
  // The pointer of the value being read in each of the first `levels` open containers.
  std::string pointer(std::size_t levels) const {
    std::string out;
    for (std::size_t k = 0; k < levels && out.size() <= kMaxPointer; ++k) {
      const Frame& f = frames_[k];
      out += f.array ? "/" + std::to_string(f.count > 0 ? f.count - 1 : 0) : json_pointer_segment(f.key);
    }
    return out;
  }
  // The pointer of a value that failed before its event (the innermost array has not counted it yet).
  std::string pending_pointer() const {
    if (depth_ == 0) return "";
    const Frame& f = frames_[depth_ - 1];
    return pointer(depth_ - 1) + (f.array ? "/" + std::to_string(f.count) : json_pointer_segment(f.key));
  }

  std::string_view text_;
  nlohmann::json_sax<json>& inner_;
  JsonLimits limits_;
  std::vector<Frame> frames_;
  std::size_t depth_ = 0;
};

/// The DOM, built from the (guarded) events; containers are held by pointer while they are filled (object members
/// live in a std::map, and an array is appended to only after its open child is closed).
class DomBuilder final : public nlohmann::json_sax<json> {
 public:
  explicit DomBuilder(json& root) : root_(root) {}
  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(json(v)); }
  bool string(string_t& v) override { return put(json(std::move(v))); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) override {
    stack_.push_back(slot(json::object()));
    return true;
  }
  bool key(string_t& k) override {
    key_ = std::move(k);
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    stack_.push_back(slot(json::array()));
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  bool put(json&& v) {
    slot(std::move(v));
    return true;
  }
  json* slot(json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.get_ref<json::array_t&>().push_back(std::move(v));
      return &parent.get_ref<json::array_t&>().back();
    }
    json& member = parent.get_ref<json::object_t&>()[key_];
    member = std::move(v);
    return &member;
  }

  json& root_;
  std::vector<json*> stack_;
  std::string key_;
};

}  // namespace

JsonInputError::JsonInputError(Kind kind, const std::string& message, std::size_t byte, std::size_t line,
                               std::size_t column, std::string pointer)
    : ParseError(message), kind_(kind), byte_(byte), line_(line), column_(column), pointer_(std::move(pointer)) {}

std::string json_pointer_segment(std::string_view key) {
  std::string out = "/";
  out.reserve(key.size() + 1);
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out.push_back(c);
    }
  }
  return out;
}

void parse_json_events(std::string_view text, nlohmann::json_sax<json>& consumer, const JsonLimits& limits) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw JsonInputError(JsonInputError::Kind::kSyntax, "there is no JSON value (the text is empty)", 0, 1, 1, "");
  }
  Guard guard(text, consumer, limits);
  if (!json::sax_parse(text.data(), text.data() + text.size(), &guard)) {
    throw JsonInputError(JsonInputError::Kind::kSyntax, "the JSON text was not read to its end", 0, 0, 0, "");
  }
}

json parse_json_strict(std::string_view text, const JsonLimits& limits) {
  json root;
  DomBuilder builder(root);
  parse_json_events(text, builder, limits);
  return root;
}

}  // namespace dragfleet::ingest
