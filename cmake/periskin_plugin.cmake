# periskin_add_shared_plugin(NAME <name> SOURCES ... [LIBS ...])
# Builds a plugin as a shared library libperiskin_<name>.so that `periskin` finds on
# PERISKIN_PLUGIN_PATH. The same source (with PERISKIN_PLUGIN(...)) builds in-tree with
# periskin_add_plugin. Used in-tree and, through periskinConfig.cmake, out of tree.
function(periskin_add_shared_plugin)
  cmake_parse_arguments(P "" "NAME" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  set(target periskin_${P_NAME})
  add_library(${target} MODULE ${P_SOURCES})
  if(TARGET periskin::periskin)
    target_link_libraries(${target} PRIVATE periskin::periskin ${P_LIBS})
  else()
    target_link_libraries(${target} PRIVATE periskin ${P_LIBS})
  endif()
  target_compile_definitions(${target} PRIVATE PERISKIN_PLUGIN_SHARED ${P_DEFINITIONS})
  set_target_properties(${target} PROPERTIES PREFIX "lib" OUTPUT_NAME periskin_${P_NAME}
    CXX_VISIBILITY_PRESET hidden CXX_STANDARD 17)
endfunction()
