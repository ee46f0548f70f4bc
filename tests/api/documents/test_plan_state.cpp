// A job's states by name, and which of them are final.
#include <optional>

#include <gtest/gtest.h>

#include <mirsplan/api/resources.h>

namespace mirsplan {
namespace {

TEST(PlanState, NamesRoundTripAndUnknownNamesAreRefused) {
  const char* names[] = {"queued", "running", "succeeded", "failed", "cancelled"};
  int i = 0;
  for (const api::PlanState state : api::kPlanStates) {
    EXPECT_STREQ(api::plan_state_name(state), names[i++]);
    EXPECT_EQ(api::parse_plan_state(api::plan_state_name(state)), state);
  }
  EXPECT_EQ(api::parse_plan_state("done"), std::nullopt);
  EXPECT_EQ(api::parse_plan_state("Queued"), std::nullopt);
  EXPECT_FALSE(api::is_final(api::PlanState::queued));
  EXPECT_FALSE(api::is_final(api::PlanState::running));
  EXPECT_TRUE(api::is_final(api::PlanState::succeeded));
  EXPECT_TRUE(api::is_final(api::PlanState::failed));
  EXPECT_TRUE(api::is_final(api::PlanState::cancelled));
}

}  // namespace
}  // namespace mirsplan
