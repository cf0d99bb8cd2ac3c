# Unit tests (label unit), benchmarks (label bench), tests on real vcan (label vcan),
# loop timing against cyclictest (label timing), fuzz targets (label fuzz, HIL_FUZZ=ON).
if(HIL_FUZZ)
  add_custom_target(fuzz)  # fuzz targets add themselves: add_dependencies(fuzz <target>)
endif()
foreach(dir support model tire sevendof dbc can rt lcm ecu sim systemd)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(spy)  # hil-spy under a virtual display (label gui)
