#pragma once
// Counts calls of the global operator new of the test binary (replaced in
// allocation_counter.cpp, its own translation unit so that no caller sees an inlined
// malloc/free pair).
namespace hil::model::test {
long allocation_count();
}
