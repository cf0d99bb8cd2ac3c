#pragma once
// Counts calls of the global operator new (replaced in allocation_counter.cpp, a
// separate file so that the compiler does not pair the replacement's malloc and free
// with the library's inline new and delete).
namespace hil::model::test {

void start_counting_allocations();
long stop_counting_allocations();  // allocations since start

}  // namespace hil::model::test
