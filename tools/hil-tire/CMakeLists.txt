# hil-tire: evaluate a tire (.tir or a vehicle's tire) to CSV, draw curves to PNG.
add_executable(hil-tire main.cpp value_list.cpp tire_table.cpp tire_source.cpp
                        characteristic_curves.cpp plot_runner.cpp)
target_link_libraries(hil-tire PRIVATE hil_model yaml-cpp CLI11::CLI11)
hil_warnings(hil-tire)
# The plot script lives next to the executable, in the build tree as when installed.
configure_file(hil-tire-plot.py ${CMAKE_CURRENT_BINARY_DIR}/hil-tire-plot.py COPYONLY)
install(TARGETS hil-tire RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS hil-tire-plot.py DESTINATION ${CMAKE_INSTALL_BINDIR})
