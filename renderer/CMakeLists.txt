# SPDX-License-Identifier: MIT
# ocast-render: runtime dependencies are GL/EGL (through libepoxy), GLFW, libpng and the JSON
# format library (header-only nlohmann-json and valijson); none of the preprocessing libraries.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glfw3 3.3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

file(GLOB shader_files ${CMAKE_SOURCE_DIR}/shaders/*.glsl ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/generated/shaders.cpp -DDIR=${CMAKE_SOURCE_DIR}/shaders
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders)

# The renderer's library, shared with the tests and the shader-compilation helper.
add_library(ocast_render STATIC
  src/geo.cpp src/png_io.cpp src/scene.cpp src/options.cpp src/colormap.cpp src/legend.cpp src/shaders.cpp
  src/gl_context.cpp src/renderer.cpp src/app.cpp src/reference.cpp src/cli_options.cpp
  ${CMAKE_BINARY_DIR}/generated/shaders.cpp)
target_include_directories(ocast_render PUBLIC src)
target_link_libraries(ocast_render PUBLIC ocast_format PkgConfig::EPOXY glfw PNG::PNG CLI11::CLI11 Threads::Threads)
target_compile_definitions(ocast_render PRIVATE OCAST_VERSION="${PROJECT_VERSION}")

add_executable(ocast-render src/main.cpp)
target_link_libraries(ocast-render PRIVATE ocast_render)
add_executable(ocast-reference src/reference_main.cpp)
target_link_libraries(ocast-reference PRIVATE ocast_render)

# Writes every shader stage with its includes and one define combination expanded, for glslangValidator.
add_executable(ocast-shader-source src/shader_source_main.cpp)
target_link_libraries(ocast-shader-source PRIVATE ocast_render)
add_executable(ocast-bench src/bench_main.cpp src/bench.cpp)
target_link_libraries(ocast-bench PRIVATE ocast_render ocast_core ocast_metrics)
install(TARGETS ocast-render ocast-reference ocast-bench)
