// Lookup and Learn allocate nothing: counted through the global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "motormap/motor_map.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace mmc::motormap {
namespace {

TEST(MotorMapNoAllocTest, LookupAndLearnDoNotAllocate) {
  MotorMap m{MotorMapParams{}};
  MotorMap::Vector in(2), out(12);
  in << 1.0, -3.0;
  const long before = g_allocations.load();
  for (int i = 0; i < 2000; ++i) {
    in[0] = 0.001 * i;
    m.Learn(in, -static_cast<double>(i % 7), out);
    m.Lookup(in, out);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(m.updates(), 0);  // the learning path ran, updates included
}

}  // namespace
}  // namespace mmc::motormap
