# SPDX-License-Identifier: MIT
# The node library is data: one .glsl file per node. This target embeds them all into the
# binary; the engine also reads user folders (--nodes DIR, FXPLORER_NODES) at run time.
file(GLOB_RECURSE FX_NODE_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.json")
set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_nodes.cpp")
add_custom_command(
  OUTPUT "${embedded_cpp}"
  COMMAND ${CMAKE_COMMAND} -DNODES_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${embedded_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_nodes.cmake
  DEPENDS ${FX_NODE_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_nodes.cmake
  COMMENT "Embedding the node library (nodes/)")
add_library(fx_nodes STATIC "${embedded_cpp}")
target_include_directories(fx_nodes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(fx_nodes PUBLIC cxx_std_20)
