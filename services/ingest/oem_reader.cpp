#include "services/ingest/oem_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

namespace dragfleet::ingest {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_blanks(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < s.size()) {
    while (k < s.size() && (s[k] == ' ' || s[k] == '\t')) ++k;
    const std::size_t start = k;
    while (k < s.size() && s[k] != ' ' && s[k] != '\t') ++k;
    if (k > start) out.push_back(s.substr(start, k - start));
  }
  return out;
}

/// Longest piece of the file an error message quotes [bytes]: a line of a broken file can be the whole file.
constexpr std::size_t kExcerptBytes = 80;
/// Longest keyword the reader accepts: the CCSDS keywords have at most 20 characters.
constexpr std::size_t kMaxKeywordBytes = 64;
/// Longest epoch text handed to the epoch parser (whose message quotes it): "YYYY-MM-DDThh:mm:ss" + 9 decimals
/// + a zone designator is 38 characters.
constexpr std::size_t kMaxEpochBytes = 64;

/// The text in quotes, cut to kExcerptBytes with "..." and its length when longer. Control and non-ASCII bytes
/// are escaped later, by OemParseError, for the whole message.
std::string quoted(std::string_view s) {
  // Built by append: GCC 12 warns falsely (-Wrestrict, PR 105329) on "'" + std::string(s) + "'".
  std::string out;
  out.reserve(std::min(s.size(), kExcerptBytes) + 32);
  out.push_back('\'');
  out.append(s.substr(0, kExcerptBytes));
  if (s.size() > kExcerptBytes) out.append("...");
  out.push_back('\'');
  if (s.size() > kExcerptBytes) {
    out.append(" (");
    out.append(std::to_string(s.size()));
    out.append(" bytes)");
  }
  return out;
}

[[noreturn]] void fail(int line, std::string_view keyword, const std::string& what) {
  throw OemParseError(line, std::string(keyword), what);
}

/// A finite decimal number, or nothing.
std::optional<double> parse_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (token.empty() || ec != std::errc() || ptr != token.data() + token.size()) return std::nullopt;
  return v;
}

enum class LineKind { kBlank, kComment, kMetaStart, kMetaStop, kCovStart, kCovStop, kKeyValue, kData };

struct Line {
  int number = 0;
  LineKind kind = LineKind::kBlank;
  std::string_view text;   //!< trimmed
  std::string_view key;    //!< kKeyValue
  std::string_view value;  //!< kKeyValue, or the comment text
};

Line classify(int number, std::string_view raw) {
  Line l;
  l.number = number;
  l.text = trim(raw);
  if (l.text.empty()) return l;
  if (l.text == "META_START") l.kind = LineKind::kMetaStart;
  else if (l.text == "META_STOP") l.kind = LineKind::kMetaStop;
  else if (l.text == "COVARIANCE_START") l.kind = LineKind::kCovStart;
  else if (l.text == "COVARIANCE_STOP") l.kind = LineKind::kCovStop;
  else if (l.text == "COMMENT" || l.text.rfind("COMMENT ", 0) == 0 || l.text.rfind("COMMENT\t", 0) == 0) {
    l.kind = LineKind::kComment;
    l.value = trim(l.text.substr(7));
  } else if (const auto eq = l.text.find('='); eq != std::string_view::npos) {
    l.kind = LineKind::kKeyValue;
    l.key = trim(l.text.substr(0, eq));
    l.value = trim(l.text.substr(eq + 1));
  } else {
    l.kind = LineKind::kData;
  }
  return l;
}

struct KeyValue {
  std::string value;
  int line = 0;
};
using KeyValues = std::map<std::string, KeyValue, std::less<>>;

int version_number(const std::string& version) { return version == "1.0" ? 1 : version == "2.0" ? 2 : 3; }

void check_key_syntax(const Line& l) {
  if (l.key.empty()) fail(l.number, "", "a keyword is missing before '=' in " + quoted(l.text));
  for (const char c : l.key) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) fail(l.number, l.key, "malformed keyword " + quoted(l.key) + " (upper-case letters, digits, '_')");
  }
  if (l.key.size() > kMaxKeywordBytes) {
    fail(l.number, l.key, "keyword " + quoted(l.key) + " is longer than " + std::to_string(kMaxKeywordBytes) +
                              " characters");
  }
  if (l.value.empty()) fail(l.number, l.key, "keyword " + std::string(l.key) + " has no value");
}

void store(KeyValues& kv, const Line& l, std::string_view section) {
  if (kv.count(l.key) != 0) {
    fail(l.number, l.key,
         std::string(l.key) + " appears twice in the " + std::string(section) + " (first at line " +
             std::to_string(kv.find(l.key)->second.line) + ")");
  }
  kv.emplace(std::string(l.key), KeyValue{std::string(l.value), l.number});
}

/// An epoch of the file; `what` names it in the error ("EPOCH", "epoch of the data line").
astro::Epoch parse_epoch(std::string_view text, astro::TimeScale scale, int line, std::string_view keyword,
                         std::string_view what) {
  if (text.size() > kMaxEpochBytes) {
    fail(line, keyword, std::string(what) + ": " + quoted(text) + " is too long to be an ISO-8601 epoch");
  }
  try {
    return astro::Epoch::parse_iso8601(text, scale);
  } catch (const dragfleet::Error& e) {
    fail(line, keyword, std::string(what) + ": " + e.what());
  }
}

astro::Epoch epoch_of(const KeyValue& kv, std::string_view keyword, astro::TimeScale scale) {
  return parse_epoch(kv.value, scale, kv.line, keyword, keyword);
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

std::optional<astro::TimeScale> time_scale_of(const std::string& system) {
  if (system == "UTC") return astro::TimeScale::kUtc;
  if (system == "TAI") return astro::TimeScale::kTai;
  if (system == "GPS") return astro::TimeScale::kGps;
  if (system == "TT") return astro::TimeScale::kTt;
  return std::nullopt;
}

const std::set<std::string, std::less<>>& metadata_keywords() {
  static const std::set<std::string, std::less<>> k = {
      "OBJECT_NAME",        "OBJECT_ID",         "CENTER_NAME", "REF_FRAME",     "REF_FRAME_EPOCH",
      "TIME_SYSTEM",        "START_TIME",        "STOP_TIME",   "USEABLE_START_TIME",
      "USEABLE_STOP_TIME",  "INTERPOLATION",     "INTERPOLATION_DEGREE", "MESSAGE_ID"};
  return k;
}

class Parser {
 public:
  explicit Parser(std::string_view text) {
    // A UTF-8 byte-order mark (EF BB BF) before the first line is an encoding signature, not content (Unicode
    // 15.0 Sec. 23.8); editors on Windows write one. KVN is ASCII text, so the mark is dropped and nothing else.
    constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
    if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
    // Line ends: LF, CR LF and a lone CR (files from classic Mac OS tools and some exporters) each end one line.
    int number = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find_first_of("\r\n", start);
      if (end == std::string_view::npos) end = text.size();
      lines_.push_back(classify(++number, text.substr(start, end - start)));
      start = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
    }
  }

  OemMessage run() {
    read_header();
    while (pos_ < lines_.size()) {
      const Line& l = lines_[pos_];
      if (l.kind == LineKind::kBlank || l.kind == LineKind::kComment) {
        ++pos_;
        continue;
      }
      if (l.kind != LineKind::kMetaStart) {
        fail(l.number, l.key, "expected META_START to begin a segment, found " + quoted(l.text));
      }
      read_segment();
    }
    if (message_.segments.empty()) {
      fail(last_line(), "META_START", "the message has no segment (no META_START after the header)");
    }
    check_segment_overlaps();
    return std::move(message_);
  }

 private:
  int last_line() const { return lines_.empty() ? 1 : lines_.back().number; }

  void read_header() {
    // The first non-blank line must be the version (502.0-B-2 Sec. 5.2.1: "The first header line must be the
    // first non-blank line in the file").
    while (pos_ < lines_.size() && lines_[pos_].kind == LineKind::kBlank) ++pos_;
    if (pos_ == lines_.size()) fail(1, "CCSDS_OEM_VERS", "empty message: expected CCSDS_OEM_VERS = 2.0");
    const Line& first = lines_[pos_];
    if (first.kind != LineKind::kKeyValue || first.key != "CCSDS_OEM_VERS") {
      fail(first.number, "CCSDS_OEM_VERS",
           "the message must begin with CCSDS_OEM_VERS, found " + quoted(first.text));
    }
    if (first.value != "1.0" && first.value != "2.0" && first.value != "3.0") {
      fail(first.number, "CCSDS_OEM_VERS",
           "CCSDS_OEM_VERS " + quoted(first.value) + " is not a supported version (1.0, 2.0, 3.0)");
    }
    message_.header.version = std::string(first.value);
    version_ = version_number(message_.header.version);
    ++pos_;
    KeyValues kv;
    for (; pos_ < lines_.size(); ++pos_) {
      const Line& l = lines_[pos_];
      if (l.kind == LineKind::kBlank) continue;
      if (l.kind == LineKind::kComment) {
        message_.header.comments.emplace_back(l.value);
        continue;
      }
      if (l.kind == LineKind::kMetaStart) break;
      if (l.kind != LineKind::kKeyValue) {
        fail(l.number, "", "expected KEYWORD = value in the header, found " + quoted(l.text));
      }
      check_key_syntax(l);
      // Header keywords of 502.0-B-3: CREATION_DATE, ORIGINATOR; CLASSIFICATION and MESSAGE_ID are new in
      // version 3.0 and refused in earlier ones (502.0-B-2 has neither).
      const bool v3_only = l.key == "CLASSIFICATION" || l.key == "MESSAGE_ID";
      if (v3_only && version_ < 3) {
        fail(l.number, l.key, std::string(l.key) + " is not part of CCSDS_OEM_VERS " + message_.header.version +
                                  " (it was added in version 3.0)");
      }
      if (l.key != "CREATION_DATE" && l.key != "ORIGINATOR" && !v3_only) {
        fail(l.number, l.key, "unknown header keyword " + quoted(l.key));
      }
      store(kv, l, "header");
    }
    const int at = pos_ < lines_.size() ? lines_[pos_].number : last_line();
    for (const char* required : {"CREATION_DATE", "ORIGINATOR"}) {
      if (kv.count(required) == 0) fail(at, required, std::string("mandatory header keyword ") + required + " is missing");
    }
    message_.header.creation_date = epoch_of(kv.at("CREATION_DATE"), "CREATION_DATE", astro::TimeScale::kUtc);
    message_.header.originator = kv.at("ORIGINATOR").value;
    if (kv.count("MESSAGE_ID") != 0) message_.header.message_id = kv.at("MESSAGE_ID").value;
    if (kv.count("CLASSIFICATION") != 0) message_.header.classification = kv.at("CLASSIFICATION").value;
    if (pos_ == lines_.size()) fail(last_line(), "META_START", "the message has no segment (no META_START)");
  }

  void read_segment() {
    OemSegment seg;
    const Line& start = lines_[pos_];
    seg.metadata.line = start.number;
    ++pos_;
    KeyValues kv;
    int stop_line = 0;
    for (; pos_ < lines_.size(); ++pos_) {
      const Line& l = lines_[pos_];
      if (l.kind == LineKind::kBlank) continue;
      if (l.kind == LineKind::kComment) {
        seg.metadata.comments.emplace_back(l.value);
        continue;
      }
      if (l.kind == LineKind::kMetaStop) {
        stop_line = l.number;
        ++pos_;
        break;
      }
      if (l.kind != LineKind::kKeyValue) {
        fail(l.number, "", "expected KEYWORD = value or META_STOP in the metadata, found " + quoted(l.text));
      }
      check_key_syntax(l);
      if (metadata_keywords().count(l.key) == 0) fail(l.number, l.key, "unknown metadata keyword " + quoted(l.key));
      if (l.key == "REF_FRAME_EPOCH" && version_ < 2) {
        fail(l.number, l.key, "REF_FRAME_EPOCH is not part of CCSDS_OEM_VERS 1.0");
      }
      if (l.key == "MESSAGE_ID" && version_ < 3) {
        fail(l.number, l.key, "MESSAGE_ID is not part of CCSDS_OEM_VERS " + message_.header.version +
                                  " (it was added in version 3.0)");
      }
      store(kv, l, "metadata");
    }
    if (stop_line == 0) fail(start.number, "META_STOP", "META_START at line " + std::to_string(start.number) +
                                                            " has no META_STOP");
    interpret_metadata(kv, stop_line, seg.metadata);
    read_data(seg);
    message_.segments.push_back(std::move(seg));
  }

  void interpret_metadata(const KeyValues& kv, int stop_line, OemMetadata& m) {
    for (const char* required :
         {"OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM", "START_TIME", "STOP_TIME"}) {
      if (kv.count(required) == 0) {
        fail(stop_line, required, std::string("mandatory metadata keyword ") + required +
                                      " is missing in the segment starting at line " + std::to_string(m.line));
      }
    }
    m.object_name = kv.at("OBJECT_NAME").value;
    m.object_id = kv.at("OBJECT_ID").value;
    m.center_name = kv.at("CENTER_NAME").value;
    m.ref_frame = kv.at("REF_FRAME").value;
    m.time_system = upper(kv.at("TIME_SYSTEM").value);
    const std::optional<astro::TimeScale> scale = time_scale_of(m.time_system);
    if (!scale) {
      fail(kv.at("TIME_SYSTEM").line, "TIME_SYSTEM",
           "TIME_SYSTEM " + quoted(m.time_system) + " is not supported (UTC, TAI, GPS, TT)");
    }
    m.time_scale = *scale;
    m.start_time = epoch_of(kv.at("START_TIME"), "START_TIME", m.time_scale);
    m.stop_time = epoch_of(kv.at("STOP_TIME"), "STOP_TIME", m.time_scale);
    if (m.stop_time < m.start_time) {
      fail(kv.at("STOP_TIME").line, "STOP_TIME", "STOP_TIME is before START_TIME");
    }
    if (auto it = kv.find("REF_FRAME_EPOCH"); it != kv.end()) {
      m.ref_frame_epoch = epoch_of(it->second, "REF_FRAME_EPOCH", m.time_scale);
    }
    const auto us = kv.find("USEABLE_START_TIME");
    const auto ue = kv.find("USEABLE_STOP_TIME");
    if ((us == kv.end()) != (ue == kv.end())) {
      const bool has_start = us != kv.end();
      fail(has_start ? us->second.line : ue->second.line,
           has_start ? "USEABLE_STOP_TIME" : "USEABLE_START_TIME",
           has_start ? "USEABLE_START_TIME is given without USEABLE_STOP_TIME"
                     : "USEABLE_STOP_TIME is given without USEABLE_START_TIME");
    }
    if (us != kv.end()) {
      m.useable_start_time = epoch_of(us->second, "USEABLE_START_TIME", m.time_scale);
      m.useable_stop_time = epoch_of(ue->second, "USEABLE_STOP_TIME", m.time_scale);
      if (*m.useable_stop_time < *m.useable_start_time) {
        fail(ue->second.line, "USEABLE_STOP_TIME", "USEABLE_STOP_TIME is before USEABLE_START_TIME");
      }
      if (*m.useable_start_time < m.start_time) {
        fail(us->second.line, "USEABLE_START_TIME", "USEABLE_START_TIME is before START_TIME");
      }
      if (m.stop_time < *m.useable_stop_time) {
        fail(ue->second.line, "USEABLE_STOP_TIME", "USEABLE_STOP_TIME is after STOP_TIME");
      }
    }
    if (auto it = kv.find("INTERPOLATION"); it != kv.end()) {
      m.interpolation = it->second.value;
      if (kv.count("INTERPOLATION_DEGREE") == 0) {
        fail(it->second.line, "INTERPOLATION_DEGREE", "INTERPOLATION is given without INTERPOLATION_DEGREE");
      }
    }
    if (auto it = kv.find("INTERPOLATION_DEGREE"); it != kv.end()) {
      const std::string& v = it->second.value;
      int degree = 0;
      const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), degree);
      if (ec != std::errc() || ptr != v.data() + v.size() || degree < 0) {
        fail(it->second.line, "INTERPOLATION_DEGREE",
             "INTERPOLATION_DEGREE " + quoted(v) + " is not a non-negative integer");
      }
      m.interpolation_degree = degree;
    }
    if (auto it = kv.find("MESSAGE_ID"); it != kv.end()) m.message_id = it->second.value;
  }

  void read_data(OemSegment& seg) {
    const OemMetadata& m = seg.metadata;
    std::size_t columns = 0;
    int first_data_line = 0;
    for (; pos_ < lines_.size(); ++pos_) {
      const Line& l = lines_[pos_];
      if (l.kind == LineKind::kBlank) continue;
      if (l.kind == LineKind::kComment) {
        seg.data_comments.emplace_back(l.value);
        continue;
      }
      if (l.kind == LineKind::kMetaStart) break;
      if (l.kind == LineKind::kCovStart) {
        if (version_ < 2) fail(l.number, "COVARIANCE_START", "covariance blocks are not part of CCSDS_OEM_VERS 1.0");
        if (seg.states.empty()) {
          fail(l.number, "COVARIANCE_START",
               "the segment starting at line " + std::to_string(m.line) +
                   " has no ephemeris data lines before COVARIANCE_START");
        }
        ++pos_;
        read_covariance(seg, l.number);
        break;
      }
      if (l.kind != LineKind::kData) {
        fail(l.number, l.key, "expected an ephemeris data line, META_START or COVARIANCE_START, found " +
                                  quoted(l.text));
      }
      const std::vector<std::string_view> tokens = split_blanks(l.text);
      const std::size_t values = tokens.size() - 1;
      if (values != 6 && values != 9) {
        fail(l.number, "", "an ephemeris data line holds an epoch and 6 numbers (x y z vx vy vz), or 9 with "
                           "accelerations; found " + std::to_string(values) + " values");
      }
      if (values == 9 && version_ < 2) {
        fail(l.number, "", "acceleration columns are not part of CCSDS_OEM_VERS 1.0 (6 numbers expected)");
      }
      if (columns == 0) {
        columns = values;
        first_data_line = l.number;
        seg.has_accelerations = values == 9;
      } else if (values != columns) {
        fail(l.number, "", "this data line has " + std::to_string(values) + " numbers but the segment's first one (line " +
                               std::to_string(first_data_line) + ") has " + std::to_string(columns));
      }
      OemState st;
      st.line = l.number;
      st.epoch = parse_epoch(tokens[0], m.time_scale, l.number, "", "epoch of the data line");
      double v[9] = {};
      for (std::size_t k = 0; k < values; ++k) {
        const std::optional<double> x = parse_number(tokens[k + 1]);
        if (!x) fail(l.number, "", "value " + std::to_string(k + 1) + " " + quoted(tokens[k + 1]) + " is not a number");
        if (!std::isfinite(*x)) {
          fail(l.number, "", "value " + std::to_string(k + 1) + " " + quoted(tokens[k + 1]) + " is not finite");
        }
        v[k] = *x;
      }
      // OEM data lines are in km, km/s and km/s^2 (502.0-B-2 Sec. 5.2.4.1); dragfleet is SI inside.
      constexpr double kKmToM = 1000.0;
      st.r_m = astro::Vec3(v[0], v[1], v[2]) * kKmToM;
      st.v_m_s = astro::Vec3(v[3], v[4], v[5]) * kKmToM;
      if (values == 9) st.a_m_s2 = astro::Vec3(v[6], v[7], v[8]) * kKmToM;
      if (st.epoch < m.start_time || m.stop_time < st.epoch) {
        fail(l.number, "", "epoch " + std::string(tokens[0]) + " is outside START_TIME..STOP_TIME of the segment "
                           "starting at line " + std::to_string(m.line));
      }
      if (!seg.states.empty() && !(seg.states.back().epoch < st.epoch)) {
        fail(l.number, "", "epoch " + std::string(tokens[0]) + " is not after the previous data line's (line " +
                               std::to_string(seg.states.back().line) + "): epochs must increase");
      }
      seg.states.push_back(st);
    }
    if (seg.states.empty()) {
      fail(m.line, "META_START", "the segment starting at line " + std::to_string(m.line) + " has no ephemeris data lines");
    }
  }

  void read_covariance(OemSegment& seg, int cov_start_line) {
    const OemMetadata& m = seg.metadata;
    bool open = false;
    int row = 0;
    OemCovariance cov;
    auto close_matrix = [&](int at) {
      if (!open) return;
      if (row != 6) {
        fail(at, "", "the covariance matrix with EPOCH at line " + std::to_string(cov.line) + " has " +
                         std::to_string(row) + " of its 6 rows");
      }
      seg.covariances.push_back(cov);
      open = false;
    };
    for (; pos_ < lines_.size(); ++pos_) {
      const Line& l = lines_[pos_];
      if (l.kind == LineKind::kBlank || l.kind == LineKind::kComment) continue;
      if (l.kind == LineKind::kCovStop) {
        close_matrix(l.number);
        if (seg.covariances.empty()) {
          fail(l.number, "COVARIANCE_STOP", "the covariance block starting at line " +
                                                std::to_string(cov_start_line) + " holds no matrix");
        }
        ++pos_;
        // After COVARIANCE_STOP only a new segment (or the end) may follow.
        for (; pos_ < lines_.size(); ++pos_) {
          const Line& n = lines_[pos_];
          if (n.kind == LineKind::kBlank || n.kind == LineKind::kComment) continue;
          if (n.kind == LineKind::kMetaStart) return;
          fail(n.number, n.key, "expected META_START after COVARIANCE_STOP, found " + quoted(n.text));
        }
        return;
      }
      if (l.kind == LineKind::kKeyValue) {
        check_key_syntax(l);
        if (l.key == "EPOCH") {
          close_matrix(l.number);
          cov = OemCovariance{};
          cov.line = l.number;
          cov.epoch = parse_epoch(l.value, m.time_scale, l.number, "EPOCH", "EPOCH");
          if (cov.epoch < m.start_time || m.stop_time < cov.epoch) {
            fail(l.number, "EPOCH", "covariance EPOCH " + std::string(l.value) +
                                        " is outside START_TIME..STOP_TIME of the segment starting at line " +
                                        std::to_string(m.line));
          }
          open = true;
          row = 0;
          continue;
        }
        if (l.key == "COV_REF_FRAME") {
          if (!open) fail(l.number, l.key, "COV_REF_FRAME before the EPOCH of a covariance matrix");
          if (row != 0) fail(l.number, l.key, "COV_REF_FRAME must come before the matrix rows");
          if (cov.frame) fail(l.number, l.key, "COV_REF_FRAME appears twice for one matrix");
          cov.frame = std::string(l.value);
          continue;
        }
        fail(l.number, l.key, "unknown covariance keyword " + quoted(l.key) + " (EPOCH, COV_REF_FRAME)");
      }
      if (l.kind != LineKind::kData) {
        fail(l.number, l.key, "expected a covariance row, EPOCH or COVARIANCE_STOP, found " + quoted(l.text));
      }
      if (!open) fail(l.number, "EPOCH", "covariance row before the EPOCH keyword of its matrix");
      if (row == 6) {
        fail(l.number, "", "the covariance matrix with EPOCH at line " + std::to_string(cov.line) +
                               " has more than 6 rows");
      }
      const std::vector<std::string_view> tokens = split_blanks(l.text);
      if (tokens.size() != static_cast<std::size_t>(row + 1)) {
        fail(l.number, "", "row " + std::to_string(row + 1) + " of a lower-triangular covariance holds " +
                               std::to_string(row + 1) + " numbers, found " + std::to_string(tokens.size()));
      }
      for (int c = 0; c <= row; ++c) {
        const std::optional<double> x = parse_number(tokens[static_cast<std::size_t>(c)]);
        if (!x || !std::isfinite(*x)) {
          fail(l.number, "", "covariance value " + quoted(tokens[static_cast<std::size_t>(c)]) +
                                 " is not a finite number");
        }
        // km^2, km^2/s, km^2/s^2 -> m^2, m^2/s, m^2/s^2: every entry scales by (1000 m/km)^2.
        const double si = *x * 1e6;
        cov.covariance_si(row, c) = si;
        cov.covariance_si(c, row) = si;
      }
      ++row;
    }
    fail(cov_start_line, "COVARIANCE_STOP",
         "COVARIANCE_START at line " + std::to_string(cov_start_line) + " has no COVARIANCE_STOP");
  }

  void check_segment_overlaps() const {
    // Segments of one object follow each other in time (502.0-B-2 Sec. 5.1.3: a new segment for a new span).
    std::map<std::string, const OemSegment*> last;
    for (const OemSegment& seg : message_.segments) {
      const auto it = last.find(seg.metadata.object_id);
      if (it != last.end()) {
        const OemMetadata& prev = it->second->metadata;
        if (seg.metadata.useable_start() < prev.useable_stop()) {
          fail(seg.metadata.line, "START_TIME",
               "the segment starting at line " + std::to_string(seg.metadata.line) + " overlaps in time the segment "
               "of the same OBJECT_ID " + quoted(seg.metadata.object_id) + " starting at line " +
                   std::to_string(prev.line));
        }
      }
      last[seg.metadata.object_id] = &seg;
    }
  }

  std::vector<Line> lines_;
  std::size_t pos_ = 0;
  int version_ = 2;
  OemMessage message_;
};

}  // namespace

namespace {
// "line N: KEYWORD: message" unless the message already names the keyword.
std::string located(int line, const std::string& keyword, const std::string& message) {
  std::string out = "line ";
  out += std::to_string(line);
  out += ": ";
  if (!keyword.empty() && message.find(keyword) == std::string::npos) {
    out += keyword;
    out += ": ";
  }
  out += message;
  return out;
}

// Printable ASCII as is, a backslash doubled, every other byte as \xNN: a NUL of the file no longer ends what()
// early, a control byte cannot rewrite a terminal line, and the message is valid UTF-8 (and JSON-safe) even when
// an excerpt was cut inside a multi-byte character.
std::string escaped(std::string_view s) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto b = static_cast<unsigned char>(ch);
    if (b == '\\') {
      out += "\\\\";
    } else if (b >= 0x20 && b < 0x7F) {
      out += ch;
    } else {
      out += "\\x";
      out += kHex[b >> 4];
      out += kHex[b & 0xF];
    }
  }
  return out;
}

// The keyword as reported: a malformed one (the file's bytes) is cut like any excerpt and escaped.
std::string reported_keyword(std::string_view keyword) {
  std::string k = escaped(keyword.substr(0, kExcerptBytes));
  if (keyword.size() > kExcerptBytes) k += "...";
  return k;
}
}  // namespace

OemParseError::OemParseError(int line, std::string keyword, const std::string& message)
    : ParseError(located(line, reported_keyword(keyword), escaped(message))),
      line_(line),
      keyword_(reported_keyword(keyword)) {}

std::size_t OemMessage::state_count() const {
  std::size_t n = 0;
  for (const auto& s : segments) n += s.states.size();
  return n;
}

std::size_t OemMessage::covariance_count() const {
  std::size_t n = 0;
  for (const auto& s : segments) n += s.covariances.size();
  return n;
}

OemMessage parse_oem(std::string_view text) { return Parser(text).run(); }

}  // namespace dragfleet::ingest
