# The real-time engine: periodic loop, hand-off to non-real-time threads, the
# signal map and the engine that ties the DBC codec, the bus and the model.
file(GLOB HIL_RT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hil_rt ${HIL_RT_SOURCES})
target_include_directories(hil_rt PUBLIC include PRIVATE src)
target_link_libraries(hil_rt PUBLIC hil_model hil_can hil_dbc Threads::Threads PRIVATE yaml-cpp)
hil_warnings(hil_rt)
