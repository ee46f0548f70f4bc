#include <gtest/gtest.h>

#include <mirsplan/api/errors.h>

#include "json/error_list.h"
#include "json/json_pointer.h"

namespace mirsplan::api {
namespace {

TEST(FormatErrors, OneLinePerErrorWithDocumentForTheEmptyPointer) {
  const std::vector<FieldError> errors = {
      {"", "invalid JSON at byte 3: x"},
      {"/objects/2/parts/0/points", "3 points, a part needs at least 4"}};
  EXPECT_EQ(format_errors(errors),
            "(document): invalid JSON at byte 3: x\n/objects/2/parts/0/points: 3 points, a part "
            "needs at least 4");
  EXPECT_EQ(format_errors({}), "");
}

TEST(ValidationError, KeepsTheErrorsAndDescribesThemInWhat) {
  const ValidationError e(
      {{"/degree", "must be an integer"}, {"/steps", "must be an integer from 2 to 10000"}});
  ASSERT_EQ(e.errors().size(), 2u);
  EXPECT_EQ(e.errors()[1].pointer, "/steps");
  EXPECT_EQ(std::string(e.what()),
            "/degree: must be an integer\n/steps: must be an integer from 2 to 10000");
}

TEST(ErrorList, ListsTheFirstHundredAndCountsTheRest) {
  ErrorList list;
  EXPECT_TRUE(list.empty());
  EXPECT_NO_THROW(list.throw_if_any());
  for (int i = 0; i < 250; ++i) list.add("/tips/" + std::to_string(i), "must be a number");
  EXPECT_EQ(list.count(), 250u);
  const std::vector<FieldError> errors = list.errors();
  ASSERT_EQ(errors.size(), ErrorList::kMaxListed + 1);
  EXPECT_EQ(errors[99].pointer, "/tips/99");
  EXPECT_EQ(errors.back().pointer, "");
  EXPECT_NE(errors.back().message.find("150 more errors omitted"), std::string::npos)
      << errors.back().message;
  EXPECT_THROW(list.throw_if_any(), ValidationError);
}

TEST(JsonPointer, EscapesTildeAndSlashInKeys) {
  EXPECT_EQ(child_pointer("", "a/b~c"), "/a~1b~0c");
  EXPECT_EQ(child_pointer("/objects", std::size_t{3}), "/objects/3");
}

}  // namespace
}  // namespace mirsplan::api
