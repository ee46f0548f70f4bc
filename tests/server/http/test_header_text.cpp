// Header values taken apart: comma lists, trimming, lower case.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "server/http/header_text.h"

namespace mirsplan::server {
namespace {

TEST(HeaderText, CommaListTrimmedSqueezedLower) {
  EXPECT_EQ(comma_list("a, b,"), (std::vector<std::string>{"a", " b", ""}));
  EXPECT_EQ(comma_list(""), (std::vector<std::string>{""}));
  EXPECT_EQ(comma_list("one"), (std::vector<std::string>{"one"}));
  EXPECT_EQ(trimmed(" \t\"x\" \r\n"), "\"x\"");
  EXPECT_EQ(trimmed(" \t "), "");
  EXPECT_EQ(squeezed_lower(" Gzip ; Q=0 "), "gzip;q=0");
}

}  // namespace
}  // namespace mirsplan::server
