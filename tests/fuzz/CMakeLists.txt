# SPDX-License-Identifier: MIT
# libFuzzer targets (clang only): configure with -DOCAST_FUZZ=ON and CXX=clang++-14.
#   document, rgb24, unpack: descriptors, the RGB24 codec and CF unpacking;
#   netcdf: whole NetCDF files through the CF reader; proxy: polygons through ocast-proxy's
#   work; scene: PLY meshes and manifests through the renderer's scene loader.
# tests/fuzz/run-long.sh runs each for minutes and writes the logs committed in tests/fuzz/logs.
set(fuzz_libs_document ocast_cf)
set(fuzz_libs_rgb24 ocast_cf)
set(fuzz_libs_unpack ocast_cf)
set(fuzz_libs_netcdf ocast_cf)
set(fuzz_libs_proxy ocast_proxy_fuzz)
set(fuzz_libs_scene ocast_format)
foreach(target document rgb24 unpack netcdf proxy scene)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize=vptr)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}})
  # CI: a few seconds from the saved corpus (new inputs go to a scratch folder, not the repo).
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp
            $<TARGET_FILE:fuzz_${target}>
            -max_total_time=5 -timeout=20 -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/scratch_${target}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/scratch_${target})
endforeach()
target_compile_definitions(fuzz_scene PRIVATE OCAST_FUZZ_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/scene")
