# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(OceanCast VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(netCDF REQUIRED)
find_package(GDAL REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIOConfig.cmake requires the command-line tools package; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(valijson REQUIRED)
if(NOT OCAST_FUZZ)
  find_package(OpenSSL REQUIRED)
  find_package(CGAL REQUIRED)
endif()

option(OCAST_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)

enable_testing()
add_subdirectory(tools)
if(OCAST_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tests)
endif()
