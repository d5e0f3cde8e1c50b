// Counts heap allocations: linking alloc_counter.cc replaces the global operator new.
#pragma once

namespace mmc::testing {

// Allocations through operator new since the program started.
long AllocationCount();

}  // namespace mmc::testing
