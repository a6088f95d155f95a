# libperiskin: everything plugins build on. One shared library (so that shared-library
# plugins and the executable share one registry, one bus and one world), built from every
# engine/<area>/*.cpp. Unit tests: engine/<area>/test/*_test.cpp become one executable per
# area (<area>_test, label unit); *_slow_test.cpp go into <area>_slow_test (label slow).

# engine/render: OpenGL through glvnd's libOpenGL + libEGL (headless), PNG files through libpng.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)

file(GLOB periskin_engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(periskin SHARED ${periskin_engine_sources})
target_include_directories(periskin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(periskin
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt yaml-cpp
  PRIVATE PkgConfig::BULLET urdfdom::urdfdom_model assimp::assimp OpenGL::OpenGL OpenGL::EGL PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(periskin PRIVATE BT_USE_DOUBLE_PRECISION
  PERISKIN_SOURCE_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
set_target_properties(periskin PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

file(GLOB periskin_engine_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area_dir ${periskin_engine_areas})
  if(IS_DIRECTORY ${area_dir}/test)
    get_filename_component(area ${area_dir} NAME)
    file(GLOB unit_sources CONFIGURE_DEPENDS ${area_dir}/test/*_test.cpp)
    file(GLOB slow_sources CONFIGURE_DEPENDS ${area_dir}/test/*_slow_test.cpp)
    if(slow_sources)
      list(REMOVE_ITEM unit_sources ${slow_sources})
    endif()
    if(unit_sources)
      periskin_add_gtest(NAME ${area}_test SOURCES ${unit_sources}
        LIBS periskin PkgConfig::BULLET LABELS unit)
    endif()
    if(slow_sources)
      periskin_add_gtest(NAME ${area}_slow_test SOURCES ${slow_sources}
        LIBS periskin PkgConfig::BULLET LABELS slow)
    endif()
  endif()
endforeach()

# Package for out-of-tree plugins: usable from the build tree (periskin_DIR=<build>) and
# after `cmake --install`.
export(TARGETS periskin NAMESPACE periskin:: FILE ${CMAKE_BINARY_DIR}/periskinTargets.cmake)
configure_file(${CMAKE_SOURCE_DIR}/cmake/periskinConfig.cmake.in
  ${CMAKE_BINARY_DIR}/periskinConfig.cmake @ONLY)
configure_file(${CMAKE_SOURCE_DIR}/cmake/periskin_plugin.cmake
  ${CMAKE_BINARY_DIR}/periskin_plugin.cmake COPYONLY)
include(GNUInstallDirs)
install(TARGETS periskin EXPORT periskinTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/engine/ DESTINATION include/engine
  FILES_MATCHING PATTERN "*.h" PATTERN "test" EXCLUDE)
install(EXPORT periskinTargets NAMESPACE periskin:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/periskin)
install(FILES ${CMAKE_BINARY_DIR}/periskinConfig.cmake ${CMAKE_SOURCE_DIR}/cmake/periskin_plugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/periskin)
