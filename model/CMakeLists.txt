# Vehicle models: twin-track 16-state, 7-DOF, tire models, powertrain.
# Sources are globbed because three strands of work (body, tires, 7-DOF) add files here.
file(GLOB HIL_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hil_model ${HIL_MODEL_SOURCES})
target_include_directories(hil_model PUBLIC include PRIVATE src)
target_link_libraries(hil_model PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
hil_warnings(hil_model)
