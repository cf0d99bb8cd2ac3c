# Twin-track model, simplified tire, powertrain: physics tests and the benchmark.
hil_gtest(NAME test_twin_track
  SOURCES test_support.cpp test_simplified_pacejka.cpp test_powertrain.cpp
          test_twin_track_physics.cpp test_twin_track_low_speed.cpp
          test_twin_track_robustness.cpp
  LIBS hil_model)
