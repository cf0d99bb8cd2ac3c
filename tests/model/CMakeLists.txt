# Twin-track model, simplified tire, powertrain: physics tests and the benchmark.
hil_gtest(NAME test_twin_track
  SOURCES test_support.cpp test_simplified_pacejka.cpp test_powertrain.cpp
          test_twin_track_physics.cpp test_twin_track_low_speed.cpp
          test_twin_track_robustness.cpp
  LIBS hil_model hil_test_counting)

# The vehicle YAML loader (needs the PAC2002 reader of the tire work for `type: pac2002`).
hil_gtest(NAME test_twin_track_config SOURCES test_twin_track_config.cpp LIBS hil_model yaml-cpp)
target_include_directories(test_twin_track_config PRIVATE ${PROJECT_SOURCE_DIR}/model/src)
target_compile_definitions(test_twin_track_config PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hil_benchmark(NAME bench_model SOURCES bench_model.cpp LIBS hil_model yaml-cpp)
target_include_directories(bench_model PRIVATE ${PROJECT_SOURCE_DIR}/model/src)
target_compile_definitions(bench_model PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Twin-track on the PAC2002 file of config/tires: standstill after a sideways slide.
hil_gtest(NAME test_twin_track_pac2002
  SOURCES test_twin_track_pac2002_standstill.cpp test_twin_track_symmetry.cpp test_support.cpp
  LIBS hil_model)
target_compile_definitions(test_twin_track_pac2002 PRIVATE HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
