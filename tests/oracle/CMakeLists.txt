# SPDX-License-Identifier: Apache-2.0
# msum_cgal_oracle: exact differential test of msum's sums against CGAL 5.5 (test-only target).
include(${CMAKE_CURRENT_SOURCE_DIR}/bridge.cmake)
file(GLOB oracle_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(msum_cgal_oracle ${oracle_srcs})
target_link_libraries(msum_cgal_oracle PRIVATE msum_cgal_bridge msum_testsupport msum GTest::gtest GTest::gtest_main)
target_compile_definitions(msum_cgal_oracle PRIVATE MSUM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
gtest_discover_tests(msum_cgal_oracle DISCOVERY_TIMEOUT 120 PROPERTIES LABELS oracle TIMEOUT 600)
