#include "services/ingest/xml_element_reader.hpp"

#include <charconv>

#include "astro/core/errors.hpp"

namespace dragfleet::ingest {

namespace {

class XmlCursor {
 public:
  explicit XmlCursor(std::string_view text) : text_(text) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError("line " + std::to_string(line_) + ": XML: " + what);
  }

  bool at_end() const { return pos_ >= text_.size(); }
  bool starts_with(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  int line() const { return line_; }

  void advance(std::size_t n = 1) {
    for (std::size_t k = 0; k < n && pos_ < text_.size(); ++k) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  /// Skips past `terminator`, returning what came before it.
  std::string_view until(std::string_view terminator, const char* what) {
    const std::size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos) fail(std::string("unterminated ") + what);
    const std::string_view body = text_.substr(pos_, end - pos_);
    advance(end - pos_ + terminator.size());
    return body;
  }

  void skip_blanks() {
    while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\r' || peek() == '\n')) advance();
  }

  std::string name() {
    const std::size_t start = pos_;
    while (!at_end()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '>' || c == '/' || c == '=') break;
      advance();
    }
    if (pos_ == start) fail("expected a name");
    std::string_view n = text_.substr(start, pos_ - start);
    if (const auto colon = n.find(':'); colon != std::string_view::npos) n.remove_prefix(colon + 1);
    return std::string(n);
  }

  /// Skips declarations, processing instructions, comments and DOCTYPE before/after elements.
  void skip_misc() {
    for (;;) {
      skip_blanks();
      if (starts_with("<?")) until("?>", "processing instruction");
      else if (starts_with("<!--")) until("-->", "comment");
      else if (starts_with("<!DOCTYPE")) {
        if (text_.substr(pos_, text_.find('>', pos_) - pos_).find('[') != std::string_view::npos) {
          fail("DOCTYPE with an internal subset is not accepted");
        }
        until(">", "DOCTYPE");
      } else return;
    }
  }

  std::string decode(std::string_view raw) const {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != '&') {
        out.push_back(raw[k]);
        continue;
      }
      const std::size_t semi = raw.find(';', k);
      if (semi == std::string_view::npos) fail("'&' without ';'");
      const std::string_view entity = raw.substr(k + 1, semi - k - 1);
      if (entity == "lt") out.push_back('<');
      else if (entity == "gt") out.push_back('>');
      else if (entity == "amp") out.push_back('&');
      else if (entity == "quot") out.push_back('"');
      else if (entity == "apos") out.push_back('\'');
      else if (entity.size() > 1 && entity[0] == '#') append_code_point(out, entity);
      else fail("unknown entity '&" + std::string(entity) + ";'");
      k = semi;
    }
    return out;
  }

 private:
  void append_code_point(std::string& out, std::string_view entity) const {
    const bool hex = entity[1] == 'x' || entity[1] == 'X';
    const std::string_view digits = entity.substr(hex ? 2 : 1);
    unsigned cp = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() || cp == 0 || cp > 0x10FFFF) {
      fail("bad character reference '&" + std::string(entity) + ";'");
    }
    // UTF-8 encoding of the code point.
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

constexpr int kMaxDepth = 32;  //!< NDM/XML documents nest 6 levels; deeper text is refused, not recursed into

void read_attributes(XmlCursor& c, XmlElement& e, bool& self_closing) {
  for (;;) {
    c.skip_blanks();
    if (c.starts_with("/>")) {
      c.advance(2);
      self_closing = true;
      return;
    }
    if (c.peek() == '>') {
      c.advance();
      self_closing = false;
      return;
    }
    if (c.at_end()) c.fail("unterminated start tag <" + e.name + ">");
    const std::string key = c.name();
    c.skip_blanks();
    if (c.peek() != '=') c.fail("attribute " + key + " without '='");
    c.advance();
    c.skip_blanks();
    const char quote = c.peek();
    if (quote != '"' && quote != '\'') c.fail("attribute " + key + ": value not quoted");
    c.advance();
    const std::string value = c.decode(c.until(std::string_view(&quote, 1), "attribute value"));
    if (!e.attributes.emplace(key, value).second) c.fail("attribute " + key + " given twice");
  }
}

XmlElement read_element(XmlCursor& c, int depth) {
  if (depth > kMaxDepth) c.fail("elements nested deeper than " + std::to_string(kMaxDepth));
  if (c.peek() != '<') c.fail("expected '<'");
  c.advance();
  XmlElement e;
  e.line = c.line();
  e.name = c.name();
  bool self_closing = false;
  read_attributes(c, e, self_closing);
  if (self_closing) return e;
  for (;;) {
    if (c.at_end()) c.fail("element <" + e.name + "> (line " + std::to_string(e.line) + ") not closed");
    if (c.starts_with("</")) {
      c.advance(2);
      const std::string end = c.name();
      c.skip_blanks();
      if (c.peek() != '>') c.fail("malformed end tag </" + end);
      c.advance();
      if (end != e.name) c.fail("end tag </" + end + "> does not close <" + e.name + ">");
      return e;
    }
    if (c.starts_with("<!--")) {
      c.until("-->", "comment");
    } else if (c.starts_with("<![CDATA[")) {
      c.advance(9);
      e.text.append(c.until("]]>", "CDATA section"));
    } else if (c.starts_with("<?")) {
      c.until("?>", "processing instruction");
    } else if (c.peek() == '<') {
      e.children.push_back(read_element(c, depth + 1));
    } else {
      std::string raw;
      while (!c.at_end() && c.peek() != '<') {
        raw.push_back(c.peek());
        c.advance();
      }
      e.text += c.decode(raw);
    }
  }
}

}  // namespace

XmlElement parse_xml_document(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  XmlCursor c(text);
  c.skip_misc();
  if (c.at_end()) c.fail("no root element");
  XmlElement root = read_element(c, 0);
  c.skip_misc();
  if (!c.at_end()) c.fail("content after the root element");
  return root;
}

}  // namespace dragfleet::ingest
