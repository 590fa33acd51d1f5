# SPDX-License-Identifier: Apache-2.0
# Unit and property tests (GoogleTest); the CGAL oracle is a separate, test-only target.
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(support)

file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/property/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*_test.cpp)
add_executable(msum_tests ${test_srcs})
target_include_directories(msum_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(msum_tests PRIVATE msum msum_testsupport GTest::gtest GTest::gtest_main)
target_compile_definitions(msum_tests PRIVATE MSUM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(msum_tests DISCOVERY_TIMEOUT 60)

# The concurrency tests alone (they are in msum_tests too): what scripts/test.sh builds and runs
# under ThreadSanitizer, so that the sanitizer build compiles two test files, not all of them.
add_executable(msum_concurrency_tests ${CMAKE_CURRENT_SOURCE_DIR}/unit/sum/concurrency_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/unit/kernel/concurrency_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/unit/apps/nfp_concurrency_test.cpp)
target_include_directories(msum_concurrency_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(msum_concurrency_tests PRIVATE msum msum_testsupport GTest::gtest GTest::gtest_main)
target_compile_definitions(msum_concurrency_tests PRIVATE MSUM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(MSUM_BUILD_CLI)
  file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
  foreach(t ${cli_tests})
    get_filename_component(n ${t} NAME_WE)
    add_test(NAME cli_${n} COMMAND bash ${t} $<TARGET_FILE:msum_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  endforeach()
endif()

if(MSUM_CGAL_ORACLE)
  add_subdirectory(oracle)
endif()
