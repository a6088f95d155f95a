# plugins/yarp: the clean-room YARP wire-protocol library (periskin_yarp_wire), its tests
# and fuzz targets, and the adapter plugin `yarp` (adapter/).

file(GLOB periskin_yarp_wire_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wire/*.cpp)
add_library(periskin_yarp_wire STATIC ${periskin_yarp_wire_sources})
set_target_properties(periskin_yarp_wire PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(periskin_yarp_wire PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(periskin_yarp_wire PUBLIC periskin Threads::Threads)

# The adapter plugin (simulator as robot, real-robot mode).
file(GLOB periskin_yarp_adapter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/adapter/*.cpp)
periskin_add_plugin(NAME yarp SOURCES ${periskin_yarp_adapter_sources} LIBS periskin_yarp_wire)

# The CLI's `periskin yarp-nameserver` (tools/periskin/yarp_nameserver_command.cpp).
set_property(GLOBAL APPEND PROPERTY PERISKIN_CLI_LIBS periskin_yarp_wire)

# Unit tests (label unit) and the longer loopback tests (label slow).
file(GLOB periskin_yarp_test_support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/support/*.cpp)
list(REMOVE_ITEM periskin_yarp_test_support ${CMAKE_CURRENT_SOURCE_DIR}/test/support/child_process.cpp)
file(GLOB periskin_yarp_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
file(GLOB periskin_yarp_slow_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_slow_test.cpp)
if(periskin_yarp_slow_tests)
  list(REMOVE_ITEM periskin_yarp_unit_tests ${periskin_yarp_slow_tests})
endif()
periskin_add_gtest(NAME yarp_wire_test
  SOURCES ${periskin_yarp_unit_tests} ${periskin_yarp_test_support}
  LIBS periskin_yarp_wire LABELS unit)
if(PERISKIN_BUILD_TESTS AND periskin_yarp_slow_tests)
  periskin_add_gtest(NAME yarp_wire_slow_test
    SOURCES ${periskin_yarp_slow_tests} ${periskin_yarp_test_support}
    LIBS periskin_yarp_wire LABELS slow)
  # nameserver_cli_slow_test runs the `periskin` executable.
  add_dependencies(yarp_wire_slow_test periskin_cli)
endif()

# libFuzzer targets, only with -DPERISKIN_FUZZ=ON and clang (see README.md).
option(PERISKIN_FUZZ "Build the libFuzzer targets of plugins/yarp (clang only)" OFF)
if(PERISKIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PERISKIN_FUZZ=ON needs clang (CXX=clang++); found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Instrument the library for coverage; the targets link the fuzzer runtime.
  target_compile_options(periskin_yarp_wire PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g)
  target_link_options(periskin_yarp_wire INTERFACE -fsanitize=address,undefined)
  foreach(fuzzer bottle_decoder handshake_decoder text_parser)
    add_executable(yarp_fuzz_${fuzzer} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${fuzzer}_fuzz.cpp)
    target_link_libraries(yarp_fuzz_${fuzzer} PRIVATE periskin_yarp_wire)
    target_compile_options(yarp_fuzz_${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined -g)
    target_link_options(yarp_fuzz_${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

# The adapter plugin's tests (test/adapter/): codecs (unit), end to end on loopback (slow).
if(PERISKIN_BUILD_TESTS)
  periskin_add_gtest(NAME yarp_adapter_test
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test/adapter/adapter_codec_test.cpp
    LIBS periskin_yarp_wire LABELS unit)
  periskin_add_gtest(NAME yarp_adapter_slow_test
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test/adapter/adapter_sim_slow_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/test/adapter/adapter_real_slow_test.cpp
    LIBS periskin_yarp_wire LABELS slow)
  # End to end with separate processes (our name server, `periskin run`, `periskin yarp-read`
  # and `yarp-rpc`; the test process plays the real robot): they run the `periskin` executable.
  periskin_add_gtest(NAME yarp_process_slow_test
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test/adapter/adapter_processes_sim_slow_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/test/adapter/adapter_processes_real_slow_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/test/support/child_process.cpp
    LIBS periskin_yarp_wire LABELS slow)
  add_dependencies(yarp_process_slow_test periskin_cli)
  # `periskin yarp-read` / `yarp-rpc` as processes against ports of the test (a few seconds).
  periskin_add_gtest(NAME yarp_cli_test
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/yarp_cli_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/test/support/child_process.cpp
    LIBS periskin_yarp_wire LABELS integration)
  add_dependencies(yarp_cli_test periskin_cli)
endif()
