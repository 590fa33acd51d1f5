# SPDX-License-Identifier: Apache-2.0
# msum: exact Minkowski sums of planar polygons (Agarwal, Flato & Halperin 2002).
cmake_minimum_required(VERSION 3.20)
project(msum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1")
# -O2 for Release too: GCC 12 at -O3 warns falsely (-Wrestrict, GCC bug 105651) on string concatenation.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(MSUM_BUILD_TESTS "Build the unit and property tests" ON)
option(MSUM_BUILD_CLI "Build the msum command-line tool" ON)
option(MSUM_BUILD_BENCH "Build the Google Benchmark suite" OFF)
option(MSUM_CGAL_ORACLE "Build the CGAL differential test and comparison bench (test-only)" OFF)
# libFuzzer binaries of tests/fuzz (clang only); compile everything with -fsanitize=fuzzer-no-link
# (and the sanitizers wanted) in CMAKE_CXX_FLAGS, as scripts/test.sh does.
option(MSUM_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(MSUM_BUILD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MSUM_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_path(GMP_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

# One static library per module; each links only the modules above it (DESIGN.md, "Modules").
function(msum_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)  # a module with no sources yet still configures
    set(srcs ${CMAKE_CURRENT_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${srcs} "// empty module\n")
  endif()
  add_library(msum_${name} STATIC ${srcs})
  target_include_directories(msum_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(msum_${name} PUBLIC ${M_DEPS})
endfunction()

msum_module(kernel)
target_include_directories(msum_kernel PUBLIC ${GMP_INCLUDE_DIR})
target_link_libraries(msum_kernel PUBLIC ${GMPXX_LIBRARY} ${GMP_LIBRARY})
msum_module(polygon DEPS msum_kernel)
msum_module(arrangement DEPS msum_polygon)
msum_module(decompose DEPS msum_arrangement)
msum_module(sum DEPS msum_decompose msum_arrangement)
msum_module(apps DEPS msum_sum)
find_package(Threads REQUIRED)
target_link_libraries(msum_apps PUBLIC Threads::Threads)  # the NFP batch's worker threads
msum_module(io DEPS msum_apps)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(msum_io PRIVATE nlohmann_json::nlohmann_json)

add_library(msum INTERFACE)
target_link_libraries(msum INTERFACE msum_io msum_apps msum_sum msum_decompose msum_arrangement msum_polygon msum_kernel)
add_library(msum::msum ALIAS msum)

if(MSUM_BUILD_CLI)
  find_package(CLI11 CONFIG REQUIRED)
  # Two executables share the command line (msum_cli_common): msum, and msum-serve, the same with
  # the HTTP server linked in. `msum serve` runs msum-serve, so that msum itself does not load
  # Debian's cpp-httplib and the TLS, zlib and brotli libraries it needs (4.7 MB of RSS per run).
  file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  set(serve_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_main.cpp)
  list(REMOVE_ITEM cli_srcs ${serve_srcs} ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
  add_library(msum_cli_common OBJECT ${cli_srcs})
  target_include_directories(msum_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  target_link_libraries(msum_cli_common PUBLIC msum CLI11::CLI11 nlohmann_json::nlohmann_json)

  add_executable(msum_cli ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
  set_target_properties(msum_cli PROPERTIES OUTPUT_NAME msum)
  target_link_libraries(msum_cli PRIVATE msum_cli_common)

  # msum serve: Debian's cpp-httplib, nlohmann-json for requests, and the page (web/) with a few
  # bundled examples compiled into the binary as byte arrays (cli/embed_assets.cmake).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  add_executable(msum_serve ${serve_srcs})
  set_target_properties(msum_serve PROPERTIES OUTPUT_NAME msum-serve)
  target_link_libraries(msum_serve PRIVATE msum_cli_common PkgConfig::HTTPLIB)
  add_dependencies(msum_cli msum_serve)  # building msum builds the server it runs

  file(GLOB web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js
       ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css)
  set(web_examples examples/fig5.dat examples/fig5_q.dat examples/knife.dat examples/star.dat examples/shapes.geojson
      tests/data/cgal/test/l_shape.dat tests/data/cgal/test/pwh1.dat tests/data/cgal/test/pwh3.dat
      tests/data/cgal/test/small_robot.dat tests/data/cgal/test/small_convex_robot.dat
      tests/data/cgal/test/comb_part1.dat tests/data/cgal/test/comb_part2.dat
      tests/data/cgal/test/fork_part1.dat tests/data/cgal/test/fork_part2.dat
      tests/data/cgal/test/star_50_1.dat tests/data/cgal/test/star_50_2.dat)
  set(web_entries "")
  set(web_depends ${web_files})
  foreach(f ${web_files})
    get_filename_component(n ${f} NAME)
    list(APPEND web_entries "${n}=${f}")
  endforeach()
  foreach(f ${web_examples})
    get_filename_component(n ${f} NAME)
    list(APPEND web_entries "examples/${n}=${CMAKE_CURRENT_SOURCE_DIR}/${f}")
    list(APPEND web_depends ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  string(REPLACE ";" "|" web_entries "${web_entries}")
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
                     COMMAND ${CMAKE_COMMAND} "-DFILES=${web_entries}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
                             -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/embed_assets.cmake
                     DEPENDS ${web_depends} ${CMAKE_CURRENT_SOURCE_DIR}/cli/embed_assets.cmake
                     COMMENT "Embedding the msum serve page and examples" VERBATIM)
  target_sources(msum_serve PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
endif()

if(MSUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MSUM_BUILD_TESTS OR MSUM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(MSUM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
