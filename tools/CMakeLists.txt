# SPDX-License-Identifier: MIT
# Schemas compiled into the binaries, so validation needs no files at run time.
set(OCAST_SCHEMAS common pack depthid dem stats proxy scene tf)
set(schema_files)
foreach(s IN LISTS OCAST_SCHEMAS)
  list(APPEND schema_files ${CMAKE_SOURCE_DIR}/schemas/${s}.schema.json)
endforeach()
string(REPLACE ";" "," schema_names "${OCAST_SCHEMAS}")
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/schemas.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/generated/schemas.cpp -DDIR=${CMAKE_SOURCE_DIR}/schemas
          "-DNAMES=${schema_names}" -P ${CMAKE_CURRENT_SOURCE_DIR}/lib/embed_schemas.cmake
  DEPENDS ${schema_files} ${CMAKE_CURRENT_SOURCE_DIR}/lib/embed_schemas.cmake
  COMMENT "Embedding JSON schemas"
  VERBATIM)

# ocast_format: formats shared with the renderer (JSON, schemas, rgb24, atomic files).
add_library(ocast_format STATIC lib/src/format.cpp lib/src/region.cpp ${CMAKE_BINARY_DIR}/generated/schemas.cpp)
target_include_directories(ocast_format PUBLIC lib/include)
target_link_libraries(ocast_format PUBLIC nlohmann_json::nlohmann_json valijson)

if(OCAST_FUZZ)
  # Fuzzing builds only what the fuzz targets exercise, instrumented.
  add_library(ocast_cf STATIC lib/src/cf.cpp lib/src/nc3_size.cpp)
  target_link_libraries(ocast_cf PUBLIC ocast_format netCDF::netcdf)
  foreach(lib ocast_format ocast_cf)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
  return()
endif()

# ocast_metrics: image error metrics (no dependencies), for ocast-compare and ocast-bench.
add_library(ocast_metrics STATIC lib/src/metrics.cpp)
target_include_directories(ocast_metrics PUBLIC lib/include)

# ocast_core: the preprocessing work (netCDF, GDAL, OpenImageIO).
add_library(ocast_core STATIC
  lib/src/cf.cpp lib/src/nc3_size.cpp lib/src/io.cpp lib/src/pack.cpp lib/src/depthid.cpp lib/src/dem.cpp
  lib/src/stats.cpp lib/src/manifest.cpp lib/src/synth.cpp lib/src/proxy.cpp lib/src/compare.cpp)
target_link_libraries(ocast_core PUBLIC ocast_format CLI11::CLI11 netCDF::netcdf GDAL::GDAL
                      PkgConfig::OIIO OpenSSL::Crypto CGAL::CGAL ocast_metrics)
target_compile_definitions(ocast_core PRIVATE OCAST_VERSION="${PROJECT_VERSION}")

foreach(tool pack depthid dem stats manifest synth proxy compare)
  add_executable(ocast-${tool} ocast-${tool}/main.cpp)
  target_link_libraries(ocast-${tool} PRIVATE ocast_core)
endforeach()
install(TARGETS ocast-pack ocast-depthid ocast-dem ocast-stats ocast-manifest ocast-synth ocast-proxy ocast-compare)
