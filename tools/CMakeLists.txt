# One folder per tool; each does one job.
foreach(tool hil-sim hil-ecu hil-latency hil-dbc hil-log hil-tire hil-offline)
  add_subdirectory(${tool})
endforeach()
add_subdirectory(hil-spy)  # a launcher script, not a binary
