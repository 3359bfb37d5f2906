// Test hooks for AstarSearch internals that a test cannot reach otherwise.
#pragma once

#include <cstdint>

namespace dynav {

// The query stamp that AstarSearch objects created afterwards start from, so a
// test can drive the query stamp counter through its wrap-around quickly.
void SetFirstQueryStampForTesting(std::uint32_t stamp);

}  // namespace dynav
