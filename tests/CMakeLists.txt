# Cross-cutting integration tests (unit tests sit next to the code, in <area>/test/).
# They run the built `periskin` executable; the slow ones build an out-of-tree plugin.
periskin_add_gtest(NAME cli_test SOURCES cli_test.cpp LIBS periskin LABELS integration)
add_dependencies(cli_test periskin_cli)
periskin_add_gtest(NAME out_of_tree_plugin_slow_test SOURCES out_of_tree_plugin_slow_test.cpp
  LIBS periskin LABELS slow)
add_dependencies(out_of_tree_plugin_slow_test periskin_cli periskin)
periskin_add_gtest(NAME robot_world_slow_test SOURCES robot_world_slow_test.cpp
  LIBS periskin LABELS slow)

# The paper's scenarios from worlds/ (label slow): one ctest entry per scenario, so that
# ctest -j runs them side by side; avoidance, controller_off and reaching load the model
# that external_objects_learning writes (fixture scenario_model).
if(PERISKIN_BUILD_TESTS)
  add_executable(scenarios_slow_test scenarios_slow_test.cpp)
  target_link_libraries(scenarios_slow_test PRIVATE periskin periskin_test_support GTest::gtest_main)
  periskin_link_builtin_plugins(scenarios_slow_test)
  function(periskin_scenario_test name filter)
    add_test(NAME scenarios.${name} COMMAND scenarios_slow_test --gtest_filter=scenarios.${filter}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(scenarios.${name} PROPERTIES LABELS slow TIMEOUT 900 ${ARGN})
  endfunction()
  periskin_scenario_test(external_objects_learning ExternalObjectsLearning FIXTURES_SETUP scenario_model)
  periskin_scenario_test(avoidance AvoidanceKeepsTheMarginOfSafety FIXTURES_REQUIRED scenario_model)
  periskin_scenario_test(controller_off SameApproachesTouchWithTheControllerOff FIXTURES_REQUIRED scenario_model)
  periskin_scenario_test(reaching ReachingTouchesTheSelectedBodyPart FIXTURES_REQUIRED scenario_model)
  periskin_scenario_test(double_touch_learning DoubleTouchLearnsATactileMotorMarginWithoutOffset)
  periskin_scenario_test(reproducible SameWorldAndSeedGiveTheSameSummary)
endif()
