# SPDX-License-Identifier: MIT
# libFuzzer targets (clang only): configure with -DOCAST_FUZZ=ON and CXX=clang++-14.
foreach(target document rgb24 unpack)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE ocast_cf)
  # CI: a few seconds from the saved corpus (new inputs go to a scratch folder, not the repo).
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 $<TARGET_FILE:fuzz_${target}>
            -max_total_time=5 -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/scratch_${target}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/scratch_${target})
endforeach()
