# SPDX-License-Identifier: Apache-2.0
# Helpers of scripts/experiments: a seeded polygon writer and, with MSUM_CGAL_ORACLE, a CGAL timer.
add_executable(msum_experiments_gen ${CMAKE_CURRENT_SOURCE_DIR}/gen_polygon.cpp)
target_link_libraries(msum_experiments_gen PRIVATE msum msum_testsupport)

if(MSUM_CGAL_ORACLE)
  include(${PROJECT_SOURCE_DIR}/tests/oracle/bridge.cmake)
  add_executable(msum_experiments_cgal ${CMAKE_CURRENT_SOURCE_DIR}/cgal_time.cpp)
  target_link_libraries(msum_experiments_cgal PRIVATE msum_cgal_bridge msum_testsupport msum)
endif()
