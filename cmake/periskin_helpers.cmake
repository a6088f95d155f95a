# Build helpers shared by engine/, plugins/ and tests/.

# periskin_add_gtest(NAME name SOURCES ... [LIBS ...] [LABELS unit|slow])
# One GoogleTest executable; its cases are discovered into CTest with the labels.
function(periskin_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT PERISKIN_BUILD_TESTS)
    return()
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} periskin_test_support GTest::gtest_main)
  periskin_link_builtin_plugins(${T_NAME})
  gtest_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}."
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600
    DISCOVERY_TIMEOUT 60)
endfunction()

# periskin_add_plugin(NAME name SOURCES ... [LIBS ...])
# An in-tree plugin: an OBJECT library whose registration (PERISKIN_PLUGIN) lands in the
# static registry of every program that links periskin_builtin_plugins.
set_property(GLOBAL PROPERTY PERISKIN_BUILTIN_PLUGINS "")
function(periskin_add_plugin)
  cmake_parse_arguments(P "" "NAME" "SOURCES;LIBS" ${ARGN})
  set(target periskin_plugin_${P_NAME})
  add_library(${target} OBJECT ${P_SOURCES})
  target_link_libraries(${target} PUBLIC periskin ${P_LIBS})
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY PERISKIN_BUILTIN_PLUGINS ${target})
endfunction()

# Libraries the `periskin` CLI links (a plugin folder's support library whose subcommand
# lives in tools/periskin/<name>_command.cpp): set_property(GLOBAL APPEND PROPERTY
# PERISKIN_CLI_LIBS my_library)
set_property(GLOBAL PROPERTY PERISKIN_CLI_LIBS "")

# Targets that need every in-tree plugin linked in (the CLI, tests that run worlds). Plugin
# folders are added after engine/, so the linking happens at the end of the top-level
# CMakeLists.txt, in periskin_finalize_plugins().
set_property(GLOBAL PROPERTY PERISKIN_PLUGIN_CONSUMERS "")
function(periskin_link_builtin_plugins target)
  set_property(GLOBAL APPEND PROPERTY PERISKIN_PLUGIN_CONSUMERS ${target})
endfunction()

function(periskin_finalize_plugins)
  get_property(plugins GLOBAL PROPERTY PERISKIN_BUILTIN_PLUGINS)
  get_property(consumers GLOBAL PROPERTY PERISKIN_PLUGIN_CONSUMERS)
  foreach(t ${consumers})
    target_link_libraries(${t} PRIVATE ${plugins})
  endforeach()
endfunction()
