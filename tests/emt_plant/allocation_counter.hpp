#pragma once
// Counts global operator new calls while counting is on (replacement operators in
// allocation_counter.cpp, a translation unit of their own so that no caller inlines them).
namespace nmg::emt_plant::test {
void start_counting_allocations();
// Stops counting; returns the allocations since start_counting_allocations().
long stop_counting_allocations();
}  // namespace nmg::emt_plant::test
