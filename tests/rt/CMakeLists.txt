hil_gtest(NAME test_rt_loop SOURCES test_periodic_loop.cpp test_handoff.cpp test_latency_summary.cpp
          LIBS hil_rt)
hil_gtest(NAME test_rt_engine SOURCES test_engine.cpp LIBS hil_rt)
hil_gtest(NAME test_rt_no_alloc SOURCES test_no_alloc.cpp LIBS hil_rt)
