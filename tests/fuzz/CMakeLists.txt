# SPDX-License-Identifier: Apache-2.0
# Fuzz targets (docs/testing.md): replayed over their corpus and regressions as CTest tests with any
# compiler, and linked with libFuzzer under clang when MSUM_BUILD_FUZZ is on.
set(msum_fuzz_targets read_dat read_wkt read_geojson validate decompose sum boolean)

foreach(t ${msum_fuzz_targets})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
  if(MSUM_BUILD_TESTS)
    add_executable(msum_fuzz_replay_${t} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(msum_fuzz_replay_${t} PRIVATE msum)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regress/${t})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regress/${t})
    endif()
    add_test(NAME fuzz_replay_${t} COMMAND msum_fuzz_replay_${t} ${inputs})
    set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS fuzz)
  endif()
  if(MSUM_BUILD_FUZZ)
    add_executable(msum_fuzz_${t} ${src})
    target_link_libraries(msum_fuzz_${t} PRIVATE msum)
    target_link_options(msum_fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
