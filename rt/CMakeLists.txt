# The real-time engine: periodic loop, hand-off to non-real-time threads, the
# signal map and the engine that ties the DBC codec, the bus and the model.
file(GLOB HIL_RT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hil_rt ${HIL_RT_SOURCES})
target_include_directories(hil_rt PUBLIC include PRIVATE src)
# TEMPORARY until the can and dbc branches land: their headers only.
if(TARGET hil_can)
  target_link_libraries(hil_rt PUBLIC hil_can)
else()
  target_include_directories(hil_rt PUBLIC ${PROJECT_SOURCE_DIR}/can/include)
endif()
if(TARGET hil_dbc)
  target_link_libraries(hil_rt PUBLIC hil_dbc)
else()
  target_include_directories(hil_rt PUBLIC ${PROJECT_SOURCE_DIR}/dbc/include)
endif()
target_link_libraries(hil_rt PUBLIC hil_model Threads::Threads PRIVATE yaml-cpp)
hil_warnings(hil_rt)
