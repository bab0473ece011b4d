#include "services/ingest/state_vector_reader.hpp"

#include "services/ingest/strict_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <array>
#include <optional>
#include <set>
#include <vector>

namespace dragfleet::ingest {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& pointer, const std::string& message) {
  throw StateVectorFormatError(pointer, message);
}

std::string upper(std::string s) {
  for (char& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

astro::TimeScale scale_of(const std::string& system) {
  if (system == "UTC") return astro::TimeScale::kUtc;
  if (system == "TAI") return astro::TimeScale::kTai;
  if (system == "GPS") return astro::TimeScale::kGps;
  if (system == "TT") return astro::TimeScale::kTt;
  fail("/time_system", "time_system '" + system + "' is not supported (UTC, TAI, GPS, TT)");
}

// The document is read with nlohmann's SAX interface straight into these raw fields (no DOM: ingest batches are
// megabytes), then interpreted once it is complete (time_system and frame may come after the states).
enum class VecKey { kNone, kRKm, kVKmS, kRM, kVMS };

/// A 3-vector as read: present or not, and how many components arrived (no heap allocation per state).
struct RawVec {
  bool present = false;
  std::size_t count = 0;
  std::array<double, 3> values{};
  std::size_t size() const { return count; }
};

struct RawState {
  std::optional<std::string> satellite, fleet, epoch, frame, od_source;
  RawVec r_km, v_km_s, r_m, v_m_s;
};

struct RawDocument {
  std::optional<std::string> fleet, frame, time_system, od_source;
  bool has_states = false;
  std::vector<RawState> states;
};

class Reader final : public nlohmann::json_sax<json> {
 public:
  RawDocument doc;

  bool null() override { return scalar("null"); }
  bool boolean(bool) override { return scalar("a boolean"); }
  bool number_integer(number_integer_t v) override { return number(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return number(v); }
  bool string(string_t& v) override {
    switch (where_) {
      case Where::kTop:
        if (top_key_ == "states") fail("/states", "states must be an array");
        assign_string(top_key_ == "fleet"       ? doc.fleet
                      : top_key_ == "frame"     ? doc.frame
                      : top_key_ == "od_source" ? doc.od_source
                                                : doc.time_system,
                      v, "/" + top_key_);
        return true;
      case Where::kState: {
        RawState& st = doc.states.back();
        if (vec_key_ != VecKey::kNone) fail(state_pointer() + "/" + state_key_, state_key_ + " must be an array of 3 numbers");
        std::optional<std::string>& field = state_key_ == "satellite" ? st.satellite
                                            : state_key_ == "fleet"   ? st.fleet
                                            : state_key_ == "epoch"   ? st.epoch
                                            : state_key_ == "od_source" ? st.od_source
                                                                      : st.frame;
        assign_string(field, v, state_pointer() + "/" + state_key_);
        return true;
      }
      case Where::kVector:
        fail(vector_pointer(), state_key_ + " component " + std::to_string(vector_->size()) + " is not a number");
      case Where::kStates:
        fail("/states/" + std::to_string(doc.states.size()), "a state must be an object");
      default:
        fail("", "the document must be a JSON object with a \"states\" array");
    }
  }
  bool binary(binary_t&) override { return scalar("binary"); }
  bool start_object(std::size_t) override {
    switch (where_) {
      case Where::kStart:
        where_ = Where::kTop;
        return true;
      case Where::kStates:
        doc.states.emplace_back();
        where_ = Where::kState;
        return true;
      case Where::kTop:
        if (top_key_ == "states") fail("/states", "states must be an array");
        fail("/" + top_key_, top_key_ + " must be a string");
      case Where::kState:
        fail(state_pointer() + "/" + state_key_, state_key_ + " has the wrong type");
      case Where::kVector:
        fail(vector_pointer(), state_key_ + " component " + std::to_string(vector_->size()) + " is not a number");
      default:
        fail("", "unexpected object");
    }
  }
  bool key(string_t& k) override {
    if (where_ == Where::kTop) {
      static const std::set<std::string> kDocKeys = {"fleet", "frame", "time_system", "od_source", "states"};
      if (kDocKeys.count(k) == 0) fail("/" + k, "unknown key '" + k + "'");
      top_key_ = k;
    } else {
      static const std::set<std::string> kStateKeys = {"satellite", "fleet", "epoch", "frame", "od_source",
                                                       "r_km",      "v_km_s", "r_m",  "v_m_s"};
      if (kStateKeys.count(k) == 0) {
        fail(state_pointer() + "/" + k, "unknown key '" + k + "' (positions are r_km or r_m, velocities v_km_s or v_m_s)");
      }
      state_key_ = k;
      vec_key_ = k == "r_km" ? VecKey::kRKm : k == "v_km_s" ? VecKey::kVKmS : k == "r_m" ? VecKey::kRM
                 : k == "v_m_s" ? VecKey::kVMS : VecKey::kNone;
    }
    return true;
  }
  bool end_object() override {
    if (where_ == Where::kState) where_ = Where::kStates;
    else if (where_ == Where::kTop) where_ = Where::kDone;
    return true;
  }
  bool start_array(std::size_t) override {
    switch (where_) {
      case Where::kTop:
        if (top_key_ != "states") fail("/" + top_key_, top_key_ + " must be a string");
        doc.has_states = true;
        doc.states.clear();
        where_ = Where::kStates;
        return true;
      case Where::kState: {
        if (vec_key_ == VecKey::kNone) fail(state_pointer() + "/" + state_key_, state_key_ + " must be a string");
        RawState& st = doc.states.back();
        auto& slot = vec_key_ == VecKey::kRKm ? st.r_km : vec_key_ == VecKey::kVKmS ? st.v_km_s
                     : vec_key_ == VecKey::kRM ? st.r_m : st.v_m_s;
        slot = RawVec{};
        slot.present = true;
        vector_ = &slot;
        where_ = Where::kVector;
        return true;
      }
      case Where::kStates:
        fail("/states/" + std::to_string(doc.states.size()), "a state must be an object");
      case Where::kVector:
        fail(vector_pointer(), state_key_ + " component " + std::to_string(vector_->size()) + " is not a number");
      default:
        fail("", "the document must be a JSON object with a \"states\" array");
    }
  }
  bool end_array() override {
    if (where_ == Where::kVector) {
      where_ = Where::kState;
      vector_ = nullptr;
    } else if (where_ == Where::kStates) {
      where_ = Where::kTop;
    }
    return true;
  }
  // Syntax errors, numbers beyond double range, duplicate keys and nesting are the strict reader's
  // (parse_json_events), which sees every event before this reader.
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  enum class Where { kStart, kTop, kStates, kState, kVector, kDone };

  std::string state_pointer() const { return "/states/" + std::to_string(doc.states.size() - 1); }
  std::string vector_pointer() const {
    return state_pointer() + "/" + state_key_ + "/" + std::to_string(vector_ != nullptr ? vector_->size() : 0);
  }
  bool number(double v) {
    if (where_ == Where::kVector) {
      if (vector_->size() >= 3) fail(state_pointer() + "/" + state_key_, state_key_ + " must be an array of 3 numbers");
      if (!std::isfinite(v)) fail(vector_pointer(), state_key_ + " component is not finite");
      vector_->values[vector_->count++] = v;
      return true;
    }
    return scalar("a number");
  }
  bool scalar(const char* what) {
    switch (where_) {
      case Where::kTop:
        if (top_key_ == "states") fail("/states", "states must be an array");
        fail("/" + top_key_, top_key_ + " must be a string, not " + what);
      case Where::kState:
        if (vec_key_ != VecKey::kNone) fail(state_pointer() + "/" + state_key_, state_key_ + " must be an array of 3 numbers");
        fail(state_pointer() + "/" + state_key_, state_key_ + " must be a string, not " + what);
      case Where::kVector:
        fail(vector_pointer(), state_key_ + " component " + std::to_string(vector_->size()) + " is not a number");
      case Where::kStates:
        fail("/states/" + std::to_string(doc.states.size()), "a state must be an object");
      default:
        fail("", "the document must be a JSON object with a \"states\" array");
    }
  }
  static void assign_string(std::optional<std::string>& field, std::string& v, const std::string& pointer) {
    if (v.empty()) fail(pointer, pointer.substr(pointer.rfind('/') + 1) + " must not be empty");
    field = std::move(v);
  }

  Where where_ = Where::kStart;
  std::string top_key_;
  std::string state_key_;
  VecKey vec_key_ = VecKey::kNone;
  RawVec* vector_ = nullptr;
};

astro::Vec3 vec3_of(const RawVec& v, const std::string& pointer, const std::string& key, double to_si) {
  if (v.count != 3) fail(pointer + "/" + key, key + " must be an array of 3 numbers");
  return astro::Vec3(v.values[0], v.values[1], v.values[2]) * to_si;
}

}  // namespace

StateVectorFormatError::StateVectorFormatError(std::string pointer, const std::string& message)
    : ParseError(pointer + ": " + message), pointer_(std::move(pointer)) {}

StateVectorDocument parse_state_vectors_json(std::string_view text) {
  Reader reader;
  try {
    parse_json_events(text, reader);
  } catch (const JsonInputError& e) {
    switch (e.kind()) {
      case JsonInputError::Kind::kDuplicateKey:
        fail(e.pointer(), "key given twice in one object: a key may appear only once");
      case JsonInputError::Kind::kNumberRange:
        fail(e.pointer(), "number beyond the range of a double (line " + std::to_string(e.line()) + ", column " +
                              std::to_string(e.column()) + ")");
      case JsonInputError::Kind::kTooDeep:
      case JsonInputError::Kind::kSyntax:
        break;
    }
    throw JsonSyntaxError(std::string("the text is not valid JSON: ") + e.what());
  }
  RawDocument& raw = reader.doc;
  StateVectorDocument out;
  out.fleet = raw.fleet;
  if (raw.time_system) out.time_system = upper(*raw.time_system);
  const astro::TimeScale scale = scale_of(out.time_system);
  const std::optional<std::string> default_frame = raw.frame ? std::optional<std::string>(upper(*raw.frame)) : std::nullopt;
  if (!raw.has_states) fail("/states", "missing key 'states'");
  if (raw.states.empty()) fail("/states", "states is empty");
  out.states.reserve(raw.states.size());
  for (std::size_t k = 0; k < raw.states.size(); ++k) {
    RawState& s = raw.states[k];
    const std::string pointer = "/states/" + std::to_string(k);
    JsonStateVector v;
    v.pointer = pointer;
    if (!s.satellite) fail(pointer + "/satellite", "missing key 'satellite'");
    if (!s.epoch) fail(pointer + "/epoch", "missing key 'epoch'");
    v.satellite = std::move(*s.satellite);
    v.fleet = std::move(s.fleet);
    if (s.od_source || raw.od_source) {
      v.od_source = s.od_source ? *s.od_source : *raw.od_source;
      if (v.od_source != "gps" && v.od_source != "tle") {
        fail(s.od_source ? pointer + "/od_source" : "/od_source",
             "od_source '" + v.od_source + "' is not one of gps, tle");
      }
    }
    try {
      v.epoch = astro::Epoch::parse_iso8601(*s.epoch, scale);
    } catch (const dragfleet::Error& e) {
      fail(pointer + "/epoch", e.what());
    }
    if (s.frame) {
      v.frame = upper(std::move(*s.frame));
    } else if (default_frame) {
      v.frame = *default_frame;
    } else {
      fail(pointer + "/frame", "no frame: give \"frame\" in the state or at the top of the document");
    }
    if (s.r_km.present == s.r_m.present) fail(pointer + "/r_km", "give exactly one of r_km and r_m");
    if (s.v_km_s.present == s.v_m_s.present) fail(pointer + "/v_km_s", "give exactly one of v_km_s and v_m_s");
    v.r_m = s.r_km.present ? vec3_of(s.r_km, pointer, "r_km", 1000.0) : vec3_of(s.r_m, pointer, "r_m", 1.0);
    v.v_m_s = s.v_km_s.present ? vec3_of(s.v_km_s, pointer, "v_km_s", 1000.0) : vec3_of(s.v_m_s, pointer, "v_m_s", 1.0);
    out.states.push_back(std::move(v));
  }
  return out;
}

}  // namespace dragfleet::ingest
