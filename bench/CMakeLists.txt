# SPDX-License-Identifier: Apache-2.0
# Benchmarks: msum_bench, msum_decompose_bench and msum_sweep_bench (Google Benchmark) and, with
# MSUM_CGAL_ORACLE, msum_compare_cgal, msum_compare_booleans and msum_compare_nfp.
find_package(benchmark REQUIRED)
include(${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt)

add_executable(msum_bench ${CMAKE_CURRENT_SOURCE_DIR}/msum_bench.cpp)
target_link_libraries(msum_bench PRIVATE msum msum_testsupport benchmark::benchmark)
target_compile_definitions(msum_bench PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(msum_decompose_bench ${CMAKE_CURRENT_SOURCE_DIR}/decompose_bench.cpp)
target_link_libraries(msum_decompose_bench PRIVATE msum msum_testsupport benchmark::benchmark)
target_compile_definitions(msum_decompose_bench PRIVATE MSUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Times the private sweep (src/arrangement/sweep_pairs.hpp) against a bounding-box scan.
add_executable(msum_sweep_bench ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bench.cpp)
target_include_directories(msum_sweep_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(msum_sweep_bench PRIVATE msum benchmark::benchmark)

if(MSUM_CGAL_ORACLE)
  include(${PROJECT_SOURCE_DIR}/tests/oracle/bridge.cmake)
  add_executable(msum_compare_cgal ${CMAKE_CURRENT_SOURCE_DIR}/compare_cgal.cpp)
  target_link_libraries(msum_compare_cgal PRIVATE msum_cgal_bridge msum_testsupport msum)
  target_include_directories(msum_compare_cgal PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the segment floor
  target_compile_definitions(msum_compare_cgal PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  add_executable(msum_compare_booleans ${CMAKE_CURRENT_SOURCE_DIR}/compare_booleans.cpp)
  target_link_libraries(msum_compare_booleans PRIVATE msum_cgal_bridge msum_testsupport msum)
  target_compile_definitions(msum_compare_booleans PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  add_executable(msum_compare_nfp ${CMAKE_CURRENT_SOURCE_DIR}/compare_nfp.cpp)
  target_link_libraries(msum_compare_nfp PRIVATE msum_cgal_bridge msum_testsupport msum)
  target_compile_definitions(msum_compare_nfp PRIVATE MSUM_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endif()
add_subdirectory(experiments)
