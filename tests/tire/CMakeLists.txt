# PAC2002 tire model, .tir reader and the hil-tire tool.
hil_gtest(NAME test_tire
  SOURCES test_pac2002_hand.cpp test_pac2002_reference.cpp test_pac2002_properties.cpp
          test_tir_file.cpp test_pac2002_mfeval.cpp
  LIBS hil_model hil_test_counting)
target_compile_definitions(test_tire PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hil_benchmark(NAME bench_tire SOURCES bench_tire.cpp LIBS hil_model)
target_compile_definitions(bench_tire PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hil_gtest(NAME test_hil_tire_cli SOURCES test_hil_tire_cli.cpp LIBS hil_model hil_test_tool)
target_compile_definitions(test_hil_tire_cli PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     HIL_TIRE_EXE="$<TARGET_FILE:hil-tire>")
add_dependencies(test_hil_tire_cli hil-tire)

# Fuzzing the .tir reader (clang, HIL_FUZZ=ON). The reader and the model are compiled
# into the target so that libFuzzer's coverage sees them; the sample files seed the
# corpus.
if(HIL_FUZZ)
  hil_fuzz_target(NAME fuzz_tir_file
                  SOURCES fuzz_tir_file.cpp ${PROJECT_SOURCE_DIR}/model/src/tir_file.cpp
                          ${PROJECT_SOURCE_DIR}/model/src/pac2002.cpp
                  SEEDS ${CMAKE_CURRENT_BINARY_DIR}/fuzz_tir_seeds MAX_LEN 20000 SECONDS 60)
  target_include_directories(fuzz_tir_file PRIVATE ${PROJECT_SOURCE_DIR}/model/include)
  file(GLOB HIL_TIR_SEEDS ${PROJECT_SOURCE_DIR}/tests/data/tires/*.tir
       ${PROJECT_SOURCE_DIR}/config/tires/*.tir)
  file(COPY ${HIL_TIR_SEEDS} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/fuzz_tir_seeds)
endif()
