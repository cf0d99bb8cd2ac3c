# Shared test instruments. hil_test_counting: counts heap allocations and mutex
# locks per thread (operator new replaced, malloc and pthread_mutex_* interposed),
# for the tests that prove a real-time path allocates and locks nothing.
add_library(hil_test_counting OBJECT counting_scope.cpp)
target_include_directories(hil_test_counting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hil_test_counting PUBLIC Threads::Threads)
hil_warnings(hil_test_counting)
hil_gtest(NAME test_counting_scope SOURCES test_counting_scope.cpp LIBS hil_test_counting)

# hil_test_tool: runs a command-line tool and collects its exit status and output.
add_library(hil_test_tool STATIC tool_run.cpp)
target_include_directories(hil_test_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
hil_warnings(hil_test_tool)
