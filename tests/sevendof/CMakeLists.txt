# 7-DOF model, manoeuvres and hil-offline (issue 3 items 7 and 9).
hil_gtest(NAME test_seven_dof
  SOURCES test_seven_dof_text_case.cpp test_seven_dof_physics.cpp test_seven_dof_low_speed.cpp
          test_seven_dof_robustness.cpp
  LIBS hil_model)
target_include_directories(test_seven_dof PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Counts operator new over the whole binary, so it stands alone.
hil_gtest(NAME test_seven_dof_alloc SOURCES test_seven_dof_alloc.cpp
  LIBS hil_model hil_test_counting)
target_include_directories(test_seven_dof_alloc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

hil_gtest(NAME test_manoeuvre SOURCES test_manoeuvre.cpp LIBS hil_model)
target_include_directories(test_manoeuvre PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The YAML loader is private (model/src/model_loaders.hpp).
hil_gtest(NAME test_seven_dof_yaml SOURCES test_seven_dof_yaml.cpp LIBS hil_model yaml-cpp)
target_include_directories(test_seven_dof_yaml PRIVATE ${PROJECT_SOURCE_DIR}/model/src)

hil_benchmark(NAME bench_seven_dof SOURCES bench_seven_dof.cpp LIBS hil_model)
target_include_directories(bench_seven_dof PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(TARGET hil-offline)
  hil_gtest(NAME test_hil_offline SOURCES test_hil_offline.cpp LIBS hil_model)
  target_compile_definitions(test_hil_offline PRIVATE HIL_OFFLINE_EXE="$<TARGET_FILE:hil-offline>")
  add_dependencies(test_hil_offline hil-offline)
endif()
