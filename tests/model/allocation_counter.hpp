#pragma once
// Counts every operator new in the test binary that links allocation_counter.cpp
// (which replaces the global allocation functions; kept in its own translation unit
// so that the compiler never inlines them into callers).
namespace hil::model::test {

long allocation_count();

}  // namespace hil::model::test
