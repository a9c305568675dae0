# SPDX-License-Identifier: MIT
# The tools side. Dependency direction (README.md, "Architecture"):
#   programs (tools/ocast-*) -> ocast_prep (tools/lib) -> ocast_format (tools/format) <- the renderer
# CLI11 is linked by programs only (through ocast_cli).

# Schemas compiled into the binaries, so validation needs no files at run time.
set(OCAST_SCHEMAS common pack depthid dem stats proxy scene tf view camera-path render-stats reference-stats compare bench-summary tiles)
set(schema_files)
foreach(s IN LISTS OCAST_SCHEMAS)
  list(APPEND schema_files ${CMAKE_SOURCE_DIR}/schemas/${s}.schema.json)
endforeach()
string(REPLACE ";" "," schema_names "${OCAST_SCHEMAS}")
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/schemas.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/generated/schemas.cpp -DDIR=${CMAKE_SOURCE_DIR}/schemas
          "-DNAMES=${schema_names}" -P ${CMAKE_CURRENT_SOURCE_DIR}/format/embed_schemas.cmake
  DEPENDS ${schema_files} ${CMAKE_CURRENT_SOURCE_DIR}/format/embed_schemas.cmake
  COMMENT "Embedding JSON schemas"
  VERBATIM)

# ocast_format: every on-disk artifact's reader and writer and the shared mathematics
# (nlohmann-json, valijson and libpng only: the renderer links it).
find_package(PNG REQUIRED)
add_library(ocast_format STATIC
  format/src/document.cpp format/src/region.cpp format/src/memory.cpp format/src/rgb24.cpp format/src/png.cpp
  format/src/atlas.cpp format/src/depthid_texture.cpp format/src/dem_texture.cpp format/src/proxy_mesh.cpp
  format/src/stats_document.cpp format/src/colour_mapping.cpp format/src/cf_time.cpp format/src/scene.cpp format/src/scene_document.cpp
  ${CMAKE_BINARY_DIR}/generated/schemas.cpp)
target_include_directories(ocast_format PUBLIC format/include)
target_link_libraries(ocast_format PUBLIC nlohmann_json::nlohmann_json valijson PRIVATE PNG::PNG)
target_compile_definitions(ocast_format PRIVATE OCAST_VERSION="${PROJECT_VERSION}")

# ocast_cli: the programs' shared command-line pieces (header-only, CLI11).
add_library(ocast_cli INTERFACE)
target_include_directories(ocast_cli INTERFACE cli/include)
target_link_libraries(ocast_cli INTERFACE ocast_format CLI11::CLI11)

if(OCAST_FUZZ)
  # Fuzzing builds only what the fuzz targets exercise, instrumented.
  add_library(ocast_cf STATIC lib/src/cf.cpp lib/src/native_grid.cpp lib/src/nc3_size.cpp lib/src/nc4_probe.cpp)
  target_include_directories(ocast_cf PUBLIC lib/include)
  target_link_libraries(ocast_cf PUBLIC ocast_format netCDF::netcdf)
  # The proxy's whole path (OGR, GEOS, CGAL) for fuzz_proxy.
  find_library(GEOS_C_LIBRARY geos_c REQUIRED)
  add_library(ocast_proxy_fuzz STATIC lib/src/proxy.cpp lib/src/descriptor.cpp)
  target_include_directories(ocast_proxy_fuzz PUBLIC lib/include)
  target_link_libraries(ocast_proxy_fuzz PUBLIC ocast_format GDAL::GDAL CGAL::CGAL ${GEOS_C_LIBRARY} OpenSSL::Crypto)
  foreach(lib ocast_format ocast_cf ocast_proxy_fuzz)
    # vptr off, as in the asan preset: CGAL's arrangements downcast DCEL records by static_cast.
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr)
  endforeach()
  return()
endif()

# ocast_metrics: image error metrics (no dependencies), for ocast-compare, ocast-bench and the tests.
add_library(ocast_metrics STATIC lib/src/metrics.cpp)
target_include_directories(ocast_metrics PUBLIC lib/include)

# ocast_prep: the preprocessing work (netCDF, GDAL, CGAL, OpenSSL; OpenImageIO for ocast-compare).
add_library(ocast_prep STATIC
  lib/src/cf.cpp lib/src/native_grid.cpp lib/src/nc3_size.cpp lib/src/nc4_probe.cpp lib/src/descriptor.cpp lib/src/pack.cpp lib/src/depthid.cpp lib/src/dem.cpp
  lib/src/stats.cpp lib/src/manifest.cpp lib/src/synth.cpp lib/src/synth_roms.cpp lib/src/proxy.cpp lib/src/compare.cpp)
target_include_directories(ocast_prep PUBLIC lib/include)
# GEOS (GDAL's own geometry engine) directly: ocast-proxy snap-rounds the footprint with it.
find_library(GEOS_C_LIBRARY geos_c REQUIRED)
target_link_libraries(ocast_prep PUBLIC ocast_format PRIVATE netCDF::netcdf GDAL::GDAL PkgConfig::OIIO OpenSSL::Crypto
                      CGAL::CGAL ${GEOS_C_LIBRARY} ocast_metrics)

foreach(tool pack depthid dem stats manifest synth proxy compare)
  add_executable(ocast-${tool} ocast-${tool}/main.cpp)
  target_link_libraries(ocast-${tool} PRIVATE ocast_prep ocast_cli)
endforeach()
install(TARGETS ocast-pack ocast-depthid ocast-dem ocast-stats ocast-manifest ocast-synth ocast-proxy ocast-compare)
