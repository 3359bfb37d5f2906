// Did-you-mean and message text helpers.
#include "world/yaml_message.h"

#include <gtest/gtest.h>

namespace dynav::yaml {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("seed", "seed"), 0);
  EXPECT_EQ(EditDistance("sed", "seed"), 1);
  EXPECT_EQ(EditDistance("raduis", "radius"), 1);  // one adjacent swap
  EXPECT_EQ(EditDistance("count", "mount"), 1);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

TEST(Suggest, PicksTheNearestPlausibleName) {
  const std::vector<std::string> keys = {"radius", "count", "max_speed", "speed"};
  EXPECT_EQ(Suggest("raduis", keys), "radius");
  EXPECT_EQ(Suggest("Count", keys), "count");
  EXPECT_EQ(Suggest("maxspeed", keys), "max_speed");
  EXPECT_EQ(Suggest("colour", keys), "");
  EXPECT_EQ(Suggest("C", {"A", "B"}), "");   // one-letter names are all one edit apart
  EXPECT_EQ(Suggest("a", {"A", "B"}), "A");  // but case still counts
}

TEST(Quote, KeepsMessagesOnOneLine) {
  EXPECT_EQ(Quote("ab"), "'ab'");
  EXPECT_EQ(Quote("a\nb"), "'a\\x0Ab'");
  EXPECT_EQ(Quote(std::string(50, 'x')), "'" + std::string(40, 'x') + "...'");
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(8), "8");
  EXPECT_EQ(JoinNames({"a", "b"}), "a, b");
}

}  // namespace
}  // namespace dynav::yaml
