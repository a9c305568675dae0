# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ocast_unit_tests
  unit/test_region.cpp unit/test_cf.cpp unit/test_format.cpp unit/test_stats.cpp)
target_link_libraries(ocast_unit_tests PRIVATE ocast_core GTest::gtest_main)
target_compile_definitions(ocast_unit_tests PRIVATE OCAST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(ocast_unit_tests DISCOVERY_TIMEOUT 60)

add_executable(ocast-test-roundtrip helpers/roundtrip_check.cpp)
target_link_libraries(ocast-test-roundtrip PRIVATE netCDF::netcdf PkgConfig::OIIO nlohmann_json::nlohmann_json)
add_executable(ocast-test-validate helpers/validate_json.cpp)
target_link_libraries(ocast-test-validate PRIVATE ocast_format)

# Integration tests: the real binaries on generated and real inputs (tests/cli/*.sh).
set(OCAST_CLI_ENV
  "OCAST_BIN=$<TARGET_FILE_DIR:ocast-pack>"
  "OCAST_TEST_BIN=$<TARGET_FILE_DIR:ocast-test-roundtrip>"
  "OCAST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work"
  "OCAST_LEVITUS=/usr/share/ferret-vis/data/levitus_climatology.cdf"
  "OCAST_ETOPO20=/usr/share/ferret-vis/data/etopo20.cdf"
  "OCAST_TESTS=${CMAKE_CURRENT_SOURCE_DIR}")
function(ocast_cli_test name)
  add_test(NAME cli.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}.sh)
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${OCAST_CLI_ENV}" ${ARGN})
endfunction()

ocast_cli_test(synth FIXTURES_SETUP synth)
foreach(t pack_roundtrip levitus_roundtrip depthid dem stats manifest errors determinism help proxy)
  ocast_cli_test(${t} FIXTURES_REQUIRED synth)
endforeach()
add_executable(ocast-test-agree helpers/agree_check.cpp)
target_link_libraries(ocast-test-agree PRIVATE ocast_core)
add_executable(ocast-test-proxy helpers/proxy_check.cpp)
target_link_libraries(ocast-test-proxy PRIVATE CGAL::CGAL GDAL::GDAL PkgConfig::OIIO nlohmann_json::nlohmann_json)
