#include <string>

#include <gtest/gtest.h>

#include <mirsplan/api/documents.h>

#include "tests/support/api_test_scene.h"

namespace mirsplan::api {
namespace {

using test::has_error;
using test::validation_errors;

TEST(ParseJsonText, ParsesAValidDocument) {
  const json doc = parse_json_text(R"({"a": [1, 2.5, "x"], "b": {"c": null}})");
  EXPECT_EQ(doc["a"][1].get<double>(), 2.5);
  EXPECT_TRUE(doc["b"]["c"].is_null());
}

TEST(ParseJsonText, SyntaxErrorGivesTheBytePositionAtTheDocument) {
  const auto errors = validation_errors([] { (void)parse_json_text(R"({"a": tru})"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "");
  EXPECT_NE(errors[0].message.find("invalid JSON at byte 10"), std::string::npos)
      << errors[0].message;
  EXPECT_EQ(errors[0].message.find("[json.exception"), std::string::npos) << errors[0].message;
}

TEST(ParseJsonText, RejectsEmptyAndTruncatedText) {
  EXPECT_TRUE(has_error(validation_errors([] { (void)parse_json_text(""); }), "",
                        "invalid JSON at byte 1"));
  EXPECT_TRUE(has_error(validation_errors([] { (void)parse_json_text(R"({"objects": [)"); }), "",
                        "invalid JSON"));
  EXPECT_TRUE(has_error(validation_errors([] { (void)parse_json_text("{} {}"); }), "",
                        "invalid JSON at byte"));
}

TEST(ParseJsonText, ErrorMessageIsShortAndSerialisable) {
  // An unterminated megabyte string, and a string with a byte that is not UTF-8.
  const std::string unterminated = "{\"name\": \"" + std::string(1 << 20, 'a');
  const auto long_errors = validation_errors([&] { (void)parse_json_text(unterminated); });
  ASSERT_EQ(long_errors.size(), 1u);
  EXPECT_LT(long_errors[0].message.size(), 400u);
  EXPECT_NE(long_errors[0].message.find("..."), std::string::npos);

  const auto utf8_errors =
      validation_errors([] { (void)parse_json_text("{\"name\": \"\xff\xfe\"}"); });
  ASSERT_EQ(utf8_errors.size(), 1u);
  EXPECT_NO_THROW((void)json(utf8_errors[0].message).dump());
  EXPECT_NE(utf8_errors[0].message.find("\\xff"), std::string::npos) << utf8_errors[0].message;
}

TEST(ParseJsonText, RejectsDeepNesting) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto errors = validation_errors([&] { (void)parse_json_text(deep); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "");
  EXPECT_NE(errors[0].message.find("nested deeper than 64 levels"), std::string::npos)
      << errors[0].message;
  EXPECT_NE(errors[0].message.find("byte 65"), std::string::npos) << errors[0].message;
}

TEST(ParseJsonText, AcceptsSixtyFourLevelsAndIgnoresBracketsInStrings) {
  EXPECT_NO_THROW((void)parse_json_text(std::string(64, '[') + std::string(64, ']')));
  const std::string brackets_in_string = "[\"" + std::string(200, '[') + "\\\"{{{\"]";
  const json doc = parse_json_text(brackets_in_string);
  EXPECT_EQ(doc[0].get<std::string>().size(), 204u);
}

TEST(ParseJsonText, NumberOverflowIsRejectedAsNotFiniteAtItsField) {
  const auto errors = validation_errors([] {
    (void)parse_json_text(R"({"objects": [{"name": "a", "points": [[0, 0, 0], [1, 1e400, 0]]}]})");
  });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(has_error(errors, "/objects/0/points/1/1", "must be a finite number"));
  EXPECT_TRUE(has_error(errors, "/objects/0/points/1/1", "1e400"));

  EXPECT_TRUE(has_error(validation_errors([] { (void)parse_json_text(R"({"steps": -1e400})"); }),
                        "/steps", "must be a finite number"));
  EXPECT_TRUE(has_error(validation_errors([] { (void)parse_json_text("1e400"); }), "",
                        "must be a finite number"));
}

TEST(ParseJsonText, NonFiniteValuesBuiltInMemoryAreRejectedByTheValidators) {
  // A document assembled in code can hold infinities that text cannot.
  json doc = {{"objects",
               {{{"name", "a"},
                 {"stiffness", std::numeric_limits<double>::infinity()},
                 {"points", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}}}}}}};
  const auto errors = validation_errors([&] { (void)parse_scene(doc); });
  EXPECT_TRUE(has_error(errors, "/objects/0/stiffness", "must be a finite number"));
  EXPECT_TRUE(has_error(errors, "/objects/0/points/3/2", "must be a finite number"));
}

}  // namespace
}  // namespace mirsplan::api

namespace mirsplan::api {
namespace {

TEST(ParseJsonText, DuplicateKeysAreErrorsAtTheSecondOccurrence) {
  try {
    parse_json_text(R"({"degree": 3, "steps": 50, "degree": 20,
                        "objects": [{"name": "a"}, {"name": "b", "name": "c"}]})");
    FAIL() << "duplicates accepted";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.errors().size(), 2u);
    EXPECT_EQ(e.errors()[0].pointer, "/degree");
    EXPECT_EQ(e.errors()[0].message, "duplicate key: \"degree\" is given twice");
    EXPECT_EQ(e.errors()[1].pointer, "/objects/1/name");
  }
}

TEST(ParseJsonText, SameKeyInDifferentObjectsIsFine) {
  const json doc =
      parse_json_text(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [[1, {"x": 3}], {"x": 4}]})");
  EXPECT_EQ(doc["c"][0][1]["x"], 3);
  EXPECT_EQ(doc["c"][1]["x"], 4);
}

}  // namespace
}  // namespace mirsplan::api
