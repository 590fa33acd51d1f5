# SPDX-License-Identifier: Apache-2.0
# Benchmarks: msum_bench and msum_decompose_bench (Google Benchmark) and, with MSUM_CGAL_ORACLE,
# msum_compare_cgal and msum_compare_booleans.
find_package(benchmark REQUIRED)
include(${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt)

add_executable(msum_bench ${CMAKE_CURRENT_SOURCE_DIR}/msum_bench.cpp)
target_link_libraries(msum_bench PRIVATE msum msum_testsupport benchmark::benchmark)
target_compile_definitions(msum_bench PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(msum_decompose_bench ${CMAKE_CURRENT_SOURCE_DIR}/decompose_bench.cpp)
target_link_libraries(msum_decompose_bench PRIVATE msum msum_testsupport benchmark::benchmark)

if(MSUM_CGAL_ORACLE)
  include(${PROJECT_SOURCE_DIR}/tests/oracle/bridge.cmake)
  add_executable(msum_compare_cgal ${CMAKE_CURRENT_SOURCE_DIR}/compare_cgal.cpp)
  target_link_libraries(msum_compare_cgal PRIVATE msum_cgal_bridge msum_testsupport msum)
  target_compile_definitions(msum_compare_cgal PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  add_executable(msum_compare_booleans ${CMAKE_CURRENT_SOURCE_DIR}/compare_booleans.cpp)
  target_link_libraries(msum_compare_booleans PRIVATE msum_cgal_bridge msum_testsupport msum)
  target_compile_definitions(msum_compare_booleans PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endif()
