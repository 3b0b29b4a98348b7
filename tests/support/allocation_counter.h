// The one counting operator new of the test programs (counting_new.cpp, linked into the
// programs that check a path allocates nothing): every allocation of the process, and those
// of threads that asked to be counted.
#pragma once
#include <cstdint>

namespace mocap::test {

// operator new calls in the whole process so far.
std::uint64_t allocations();
// Counting on (or off) for the calling thread.
void count_this_thread(bool on);
// operator new calls so far on threads while their counting was on.
std::uint64_t counted_allocations();

}  // namespace mocap::test
