# SPDX-License-Identifier: Apache-2.0
# msum_cgal_bridge: the one CGAL translation unit, shared by the oracle test and msum_compare_cgal.
if(NOT TARGET msum_cgal_bridge)
  find_package(CGAL 5.5 REQUIRED)
  include(${CMAKE_CURRENT_LIST_DIR}/../support/CMakeLists.txt)
  add_library(msum_cgal_bridge STATIC ${CMAKE_CURRENT_LIST_DIR}/cgal_bridge.cpp)
  target_include_directories(msum_cgal_bridge PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(msum_cgal_bridge PUBLIC msum_testsupport PRIVATE CGAL::CGAL)
  # CGAL's own assertions off (as in a user's release build), so that timings are fair; results
  # are checked by the oracle anyway.
  target_compile_definitions(msum_cgal_bridge PRIVATE CGAL_NDEBUG)
endif()
