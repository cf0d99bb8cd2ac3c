# PAC2002 tire model, .tir reader and the hil-tire tool.
hil_gtest(NAME test_tire
  SOURCES test_pac2002_hand.cpp test_pac2002_reference.cpp test_pac2002_properties.cpp
          test_tir_file.cpp
  LIBS hil_model)
target_compile_definitions(test_tire PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hil_benchmark(NAME bench_tire SOURCES bench_tire.cpp LIBS hil_model)
target_compile_definitions(bench_tire PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
