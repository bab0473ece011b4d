// JSON state-vector reader: the document format of services/ingest/state_vector_reader.hpp. Every refusal must
// name the JSON pointer of the offending value.
#include <gtest/gtest.h>

#include <string>

#include "services/ingest/state_vector_reader.hpp"
#include "services/ingest/strict_json.hpp"

namespace {

using dragfleet::ingest::JsonInputError;
using dragfleet::ingest::JsonSyntaxError;
using dragfleet::ingest::parse_json_strict;
using dragfleet::ingest::parse_state_vectors_json;
using dragfleet::ingest::StateVectorFormatError;

std::string pointer_of_error(const std::string& text) {
  try {
    parse_state_vectors_json(text);
  } catch (const StateVectorFormatError& e) {
    return e.pointer();
  }
  return "(accepted)";
}

TEST(StateVectorReader, ReadsKmAndMetres) {
  const auto doc = parse_state_vectors_json(R"({"fleet":"f","frame":"gcrf","states":[
      {"satellite":"a","epoch":"2024-03-01T00:00:00.000Z","r_km":[6878.137,0,0],"v_km_s":[0,7.6,0]},
      {"satellite":"b","epoch":"2024-03-01T00:00:00Z","frame":"ITRF","r_m":[6878137,0,0],"v_m_s":[0,7600,0]}]})");
  ASSERT_EQ(doc.states.size(), 2u);
  EXPECT_EQ(doc.fleet.value_or(""), "f");
  EXPECT_DOUBLE_EQ(doc.states[0].r_m.x(), 6878137.0);
  EXPECT_DOUBLE_EQ(doc.states[0].v_m_s.y(), 7600.0);
  EXPECT_EQ(doc.states[0].frame, "GCRF");
  EXPECT_EQ(doc.states[1].frame, "ITRF");
  EXPECT_DOUBLE_EQ(doc.states[1].r_m.x(), 6878137.0);
  EXPECT_EQ(doc.states[1].pointer, "/states/1");
}

TEST(StateVectorReader, RefusalsNameThePointer) {
  const std::string ok_state = R"("satellite":"a","epoch":"2024-03-01T00:00:00Z","r_km":[7000,0,0],"v_km_s":[0,7.5,0])";
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","states":[{)" + ok_state + R"(,"r_mm":[1,2,3]}]})"), "/states/0/r_mm");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-03-01T00:00:00Z","r_km":[7000,0],"v_km_s":[0,7.5,0]}]})"),
            "/states/0/r_km");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-13-01T00:00:00Z","r_km":[7000,0,0],"v_km_s":[0,7.5,0]}]})"),
            "/states/0/epoch");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-03-01T00:00:00Z","r_km":[7000,"x",0],"v_km_s":[0,7.5,0]}]})"),
            "/states/0/r_km/1");
  EXPECT_EQ(pointer_of_error(R"({"states":[{)" + ok_state + "}]}"), "/states/0/frame");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","states":[]})"), "/states");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","states":[{)" + ok_state + R"(,"r_m":[1,2,3]}]})"), "/states/0/r_km");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","time_system":"TDB","states":[{)" + ok_state + "}]}"), "/time_system");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","units":"km","states":[{)" + ok_state + "}]}"), "/units");
}

TEST(StateVectorReader, MalformedJsonIsASyntaxError) {
  EXPECT_THROW(parse_state_vectors_json("{\"states\": [ {"), JsonSyntaxError);
  EXPECT_THROW(parse_state_vectors_json("{\"states\": [NaN]}"), JsonSyntaxError);
}

// The strict reader refuses nesting deeper than the limit while it reads (no recursion ever sees it): the
// 52 000-level document that crashed dragfleetd, and one level past the limit; the limit itself is read.
TEST(IngestStrictJson, NestingDeeperThanTheLimitIsRefused) {
  auto nested = [](std::size_t levels, const std::string& open, const std::string& close) {
    std::string t;
    for (std::size_t k = 0; k < levels; ++k) t += open;
    t += "1";
    for (std::size_t k = 0; k < levels; ++k) t += close;
    return t;
  };
  const std::size_t limit = dragfleet::ingest::JsonLimits{}.max_depth;
  EXPECT_EQ(limit, 64u);
  EXPECT_NO_THROW(parse_json_strict(nested(limit, "[", "]")));
  for (const auto& text : {nested(limit + 1, "[", "]"), nested(52000, "{\"panels\":", "}"), nested(52000, "[", "]")}) {
    try {
      parse_json_strict(text);
      FAIL() << "accepted " << text.size() << " bytes nested too deep";
    } catch (const JsonInputError& e) {
      EXPECT_EQ(e.kind(), JsonInputError::Kind::kTooDeep);
      EXPECT_NE(std::string(e.what()).find("deeper than 64 levels"), std::string::npos) << e.what();
      EXPECT_LE(e.pointer().size(), 1100u);
    }
  }
  try {
    parse_json_strict(nested(70, "{\"a\":", "}"));
  } catch (const JsonInputError& e) {
    std::string expected;
    for (int k = 0; k < 64; ++k) expected += "/a";
    EXPECT_EQ(e.pointer(), expected);
  }
}

// A key given twice in one object is refused with its pointer (small objects and large ones, where the check
// switches to a hash set); the same key in sibling objects is fine; pointers escape '~' and '/' (RFC 6901).
TEST(IngestStrictJson, DuplicateKeysAreRefusedWithTheirPointer) {
  auto pointer_of = [](const std::string& text) {
    try {
      parse_json_strict(text);
    } catch (const JsonInputError& e) {
      EXPECT_EQ(e.kind(), JsonInputError::Kind::kDuplicateKey) << e.what();
      EXPECT_NE(std::string(e.what()).find("only once"), std::string::npos) << e.what();
      return e.pointer();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(pointer_of(R"({"a":1,"a":2})"), "/a");
  EXPECT_EQ(pointer_of(R"({"s":[{"x":1},{"x":2,"y":{"k":1,"k":1}}]})"), "/s/1/y/k");
  EXPECT_EQ(pointer_of(R"({"x/y~":{"k":1,"k":2}})"), "/x~1y~0/k");
  EXPECT_EQ(pointer_of(R"([{"a":1},{"a":2}])"), "(accepted)");
  std::string large = "{";
  for (int k = 0; k < 100; ++k) large += "\"k" + std::to_string(k) + "\":" + std::to_string(k) + ",";
  EXPECT_EQ(pointer_of(large + "\"k99\":0}"), "/k99");
  EXPECT_EQ(pointer_of(large + "\"k100\":0}"), "(accepted)");
}

// Errors say where (line, column, byte) and what in the service's words, never the library's text.
TEST(IngestStrictJson, ErrorsAreInTheServicesWords) {
  auto error_of = [](const std::string& text) {
    try {
      parse_json_strict(text);
    } catch (const JsonInputError& e) {
      EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("parse_error"), std::string::npos) << e.what();
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error_of("{\"a\":1,\n \"b\": tru}").find("line 2, column 10 (byte 17): not a JSON value"),
            std::string::npos) << error_of("{\"a\":1,\n \"b\": tru}");
  EXPECT_NE(error_of("{\"name\": \"x\",").find("ends before the JSON value is complete"), std::string::npos);
  EXPECT_NE(error_of("{} x").find("after the end of the JSON value"), std::string::npos);
  EXPECT_NE(error_of("\"abc").find("not closed"), std::string::npos);
  EXPECT_NE(error_of("[1 2]").find("unexpected '2': ',' or ']'"), std::string::npos) << error_of("[1 2]");
  EXPECT_NE(error_of("{\"a\" 1}").find("a ':' must follow"), std::string::npos);
  EXPECT_NE(error_of("   ").find("no JSON value"), std::string::npos);
  EXPECT_NE(error_of("[NaN]").find("not a JSON value"), std::string::npos);
  try {
    parse_json_strict(R"({"s":[{"a":[1,{"z":1e400}]}]})");
    FAIL() << "1e400 accepted";
  } catch (const JsonInputError& e) {
    EXPECT_EQ(e.kind(), JsonInputError::Kind::kNumberRange);
    EXPECT_EQ(e.pointer(), "/s/0/a/1/z");
  }
  try {
    parse_json_strict("[1,\n]");
    FAIL() << "trailing comma accepted";
  } catch (const JsonInputError& e) {
    EXPECT_EQ(e.kind(), JsonInputError::Kind::kSyntax);
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 1u);
    EXPECT_EQ(e.byte(), 4u);
  }
}

// The DOM is the library's own parse of the same text (types of numbers included).
TEST(IngestStrictJson, DomEqualsTheLibrarysParse) {
  const std::string text =
      R"({"a":[1,-2,18446744073709551615,2.5e-3,"s\u00e9",true,false,null,{}],"b":{"c":[[]],"d":"x"},"":0})";
  const nlohmann::json dom = parse_json_strict(text);
  EXPECT_EQ(dom, nlohmann::json::parse(text));
  EXPECT_TRUE(dom["a"][2].is_number_unsigned());
  EXPECT_TRUE(dom["a"][1].is_number_integer());
  EXPECT_EQ(parse_json_strict("42"), nlohmann::json(42));
}

// The state-vector reader reads through the strict reader: a key given twice is refused with its pointer
// (the last value no longer silently wins), numbers beyond double range name their component, and malformed
// text is a syntax error in the service's words.
TEST(StateVectorReader, DuplicateKeysAndLibraryTextAreRefused) {
  const std::string head = R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-03-01T00:00:00Z",)";
  EXPECT_EQ(pointer_of_error(head + R"("r_km":[7000,0,0],"r_km":[1,2,3],"v_km_s":[0,7.5,0]}]})"), "/states/0/r_km");
  EXPECT_EQ(pointer_of_error(R"({"frame":"GCRF","frame":"ITRF","states":[]})"), "/frame");
  EXPECT_EQ(pointer_of_error(head + R"("r_km":[1e999,0,0],"v_km_s":[0,7.5,0]}]})"), "/states/0/r_km/0");
  try {
    parse_state_vectors_json("{\"states\": [ {");
    FAIL() << "accepted";
  } catch (const JsonSyntaxError& e) {
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 1, column"), std::string::npos) << e.what();
  }
}

}  // namespace
