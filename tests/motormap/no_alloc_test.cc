// Lookup and Learn allocate nothing.
#include <gtest/gtest.h>

#include "motormap/motor_map.h"
#include "support/alloc_counter.h"

namespace mmc::motormap {
namespace {

TEST(MotorMapNoAllocTest, LookupAndLearnDoNotAllocate) {
  MotorMap m{MotorMapParams{}};
  MotorMap::Vector in(2), out(12);
  in << 1.0, -3.0;
  const long before = mmc::testing::AllocationCount();
  for (int i = 0; i < 2000; ++i) {
    in[0] = 0.001 * i;
    m.Learn(in, -static_cast<double>(i % 7), out);
    m.Lookup(in, out);
  }
  EXPECT_EQ(mmc::testing::AllocationCount() - before, 0);
  EXPECT_GT(m.updates(), 0);  // the learning path ran, updates included
}

}  // namespace
}  // namespace mmc::motormap
