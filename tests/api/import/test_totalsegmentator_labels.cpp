#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "import/totalsegmentator_labels.h"

namespace mirsplan::api {
namespace {

// Numbers from class_map["total"] of TotalSegmentator v2 (map_to_binary.py).
TEST(TotalSegmentatorLabels, AbdominalOrgansHaveTheirV2Numbers) {
  EXPECT_EQ(totalsegmentator_label("spleen"), 1);
  EXPECT_EQ(totalsegmentator_label("kidney_right"), 2);
  EXPECT_EQ(totalsegmentator_label("kidney_left"), 3);
  EXPECT_EQ(totalsegmentator_label("liver"), 5);
  EXPECT_EQ(totalsegmentator_label("pancreas"), 7);
  EXPECT_EQ(totalsegmentator_label("colon"), 20);
  EXPECT_EQ(totalsegmentator_label("urinary_bladder"), 21);
  EXPECT_EQ(totalsegmentator_label("aorta"), 52);
  EXPECT_EQ(totalsegmentator_label("portal_vein_and_splenic_vein"), 64);
}

TEST(TotalSegmentatorLabels, UnknownNamesHaveNoNumber) {
  EXPECT_EQ(totalsegmentator_label("appendix"), std::nullopt);
  EXPECT_EQ(totalsegmentator_label("Liver"), std::nullopt);  // the names are lower case
  EXPECT_EQ(totalsegmentator_label(""), std::nullopt);
}

TEST(TotalSegmentatorLabels, TheListNamesEveryEntryOnce) {
  const auto names = totalsegmentator_label_names();
  for (const char* organ :
       {"liver", "spleen", "kidney_left", "kidney_right", "gallbladder", "stomach", "pancreas",
        "duodenum", "small_bowel", "colon", "urinary_bladder", "aorta", "inferior_vena_cava",
        "portal_vein_and_splenic_vein"}) {
    EXPECT_EQ(std::count(names.begin(), names.end(), organ), 1) << organ;
  }
  for (const auto& name : names) EXPECT_TRUE(totalsegmentator_label(name).has_value()) << name;
  const std::string list = totalsegmentator_label_list();
  EXPECT_EQ(list.rfind("spleen, kidney_right, kidney_left, gallbladder, liver", 0), 0u) << list;
  EXPECT_EQ(static_cast<std::size_t>(std::count(list.begin(), list.end(), ',')), names.size() - 1);
}

}  // namespace
}  // namespace mirsplan::api
