# plugins/pps: the peripersonal-space learner core (library periskin_pps_core), used by
# the `periskin learn`, `periskin pps-plot` and `periskin bench pps` commands and, later,
# by the engine-facing pps plugin. Unit tests: test/*_test.cpp -> pps_test (label unit).

file(GLOB pps_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(periskin_pps_core STATIC ${pps_core_sources})
target_link_libraries(periskin_pps_core PUBLIC periskin)
target_include_directories(periskin_pps_core PUBLIC ${CMAKE_SOURCE_DIR})
# Where landscape_plot.cpp finds tools/plot/pps_landscape.py (PERISKIN_TOOLS_DIR overrides).

set_property(GLOBAL APPEND PROPERTY PERISKIN_CLI_LIBS periskin_pps_core)

if(PERISKIN_BUILD_TESTS)
  file(GLOB pps_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  # As periskin_add_gtest, plus a "pps." prefix on every discovered case so that
  # `ctest -R pps` selects exactly these tests.
  add_executable(pps_test ${pps_test_sources})
  target_link_libraries(pps_test PRIVATE periskin_pps_core periskin_test_support GTest::gtest_main)
  gtest_discover_tests(pps_test
    TEST_PREFIX "pps."
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES LABELS "unit" TIMEOUT 600
    DISCOVERY_TIMEOUT 60)
endif()

# End-to-end CLI checks (pps-montecarlo, learn, pps-plot, exit codes). periskin_cli is
# defined later (tools/), which generator expressions allow.
if(PERISKIN_BUILD_TESTS)
  add_test(NAME pps.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli_test.sh $<TARGET_FILE:periskin_cli>)
  set_tests_properties(pps.cli PROPERTIES LABELS "unit" TIMEOUT 120)
endif()

# The engine-facing learner plugin (plugin/; README.md "The learner plugin"): consumes the
# skin's bus messages only. Its tests run worlds: plugin/test/*_test.cpp -> pps_plugin_test
# (label integration), *_slow_test.cpp -> pps_plugin_slow_test (label slow).
periskin_add_plugin(NAME pps SOURCES plugin/pps_plugin.cpp plugin/pps_message_types.cpp plugin/pps_compare_plugin.cpp
  LIBS periskin_pps_core)
file(GLOB pps_plugin_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/test/*_test.cpp)
file(GLOB pps_plugin_slow_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/test/*_slow_test.cpp)
if(pps_plugin_slow_tests)
  list(REMOVE_ITEM pps_plugin_tests ${pps_plugin_slow_tests})
endif()
if(pps_plugin_tests)
  periskin_add_gtest(NAME pps_plugin_test SOURCES ${pps_plugin_tests} LIBS periskin periskin_pps_core LABELS integration)
endif()
if(pps_plugin_slow_tests)
  periskin_add_gtest(NAME pps_plugin_slow_test SOURCES ${pps_plugin_slow_tests} LIBS periskin periskin_pps_core LABELS slow)
endif()
