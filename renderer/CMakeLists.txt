# SPDX-License-Identifier: MIT
# The renderer side. Dependency direction (README.md, "Architecture"):
#   programs (renderer/ocast-*) -> ocast_render_gl (gl/) -> ocast_render_cpu (cpu/) -> ocast_format (tools/format)
# ocast-render's runtime dependencies are GL/EGL (through libepoxy), GLFW, libpng and the JSON
# format library (header-only nlohmann-json and valijson); none of the preprocessing libraries.
# ocast-reference links no GL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glfw3 3.3 REQUIRED)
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

# ocast_render_cpu: camera geometry, colormaps, legend, render options and the CPU reference (no GL).
add_library(ocast_render_cpu STATIC
  cpu/geo.cpp cpu/scene_geometry.cpp cpu/options.cpp cpu/colormap.cpp cpu/legend.cpp cpu/reference.cpp cpu/view.cpp cpu/camera_path.cpp
  cpu/preintegration.cpp cpu/tileset.cpp cpu/bricks.cpp)
target_include_directories(ocast_render_cpu PUBLIC cpu)
target_link_libraries(ocast_render_cpu PUBLIC ocast_format Threads::Threads)

# ocast_render_gl: the GL context, shaders, the three-pass renderer and the headless/window jobs.
add_library(ocast_render_gl STATIC gl/gl_context.cpp gl/shaders.cpp gl/uniforms.cpp gl/renderer.cpp gl/app.cpp gl/animation.cpp
                                   ${CMAKE_BINARY_DIR}/generated/shaders.cpp)
target_include_directories(ocast_render_gl PUBLIC gl)
target_link_libraries(ocast_render_gl PUBLIC ocast_render_cpu PkgConfig::EPOXY glfw)

# The options ocast-render and ocast-reference share (CLI11).
add_library(ocast_render_cli STATIC cli/cli_options.cpp)
target_include_directories(ocast_render_cli PUBLIC cli)
target_link_libraries(ocast_render_cli PUBLIC ocast_render_cpu ocast_cli)

add_executable(ocast-render ocast-render/main.cpp)
target_link_libraries(ocast-render PRIVATE ocast_render_gl ocast_render_cli)
add_executable(ocast-reference ocast-reference/main.cpp)
target_link_libraries(ocast-reference PRIVATE ocast_render_cpu ocast_render_cli)
# The scene as 3D Tiles voxels for CesiumJS (no GL either).
add_executable(ocast-tiles ocast-tiles/main.cpp)
target_link_libraries(ocast-tiles PRIVATE ocast_render_cpu ocast_render_cli)
# Writes every shader stage with its includes and one define combination expanded, for glslangValidator.
add_executable(ocast-shader-source ocast-shader-source/main.cpp)
target_link_libraries(ocast-shader-source PRIVATE ocast_render_gl ocast_cli)
# The benchmark spans both sides: it prepares scenes with the preprocessing library.
add_executable(ocast-bench ocast-bench/main.cpp ocast-bench/bench.cpp ocast-bench/peer.cpp)
# The VTK peer script, run from the source tree (or --vtk-peer).
target_compile_definitions(ocast-bench PRIVATE OCAST_VTK_PEER="${CMAKE_CURRENT_SOURCE_DIR}/ocast-bench/vtk_peer.py")
target_link_libraries(ocast-bench PRIVATE ocast_render_gl ocast_prep ocast_metrics ocast_cli)
install(TARGETS ocast-render ocast-reference ocast-tiles ocast-bench)
