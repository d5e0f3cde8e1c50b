// Counts heap allocations: linking alloc_counter.cc puts a counting malloc in front of
// glibc's, which operator new, Eigen and C code all use.
#pragma once

namespace mmc::testing {

// Allocations through operator new since the program started.
long AllocationCount();

}  // namespace mmc::testing
