cmake_minimum_required(VERSION 3.20)
project(catoptric VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CATOPTRIC_TESTS "Build the test runner" ON)
option(CATOPTRIC_BENCH "Build the benchmarks" ON)
option(CATOPTRIC_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz-smoke.sh)" OFF)

find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
# oneTBB: the work-stealing pool behind parallel_for (src/core/parallel_for.hpp).
find_package(TBB REQUIRED)
# Clipper (libpolyclipping): exact integer Boolean operations on polygons, used by the CTM.
find_library(POLYCLIPPING_LIBRARY NAMES polyclipping REQUIRED)
# gemmi (header-only, Debian gemmi-dev) reads PDB and mmCIF in src/import; its CIF parser
# needs PEGTL (tao-pegtl-dev), which gemmi-dev does not pull in.
find_path(GEMMI_INCLUDE_DIR gemmi/pdb.hpp REQUIRED)
find_path(PEGTL_INCLUDE_DIR tao/pegtl.hpp REQUIRED)
# jemalloc replaces glibc's malloc in the programs (not in the fuzz targets, whose sanitizers
# bring their own): the build makes millions of small allocations (regions, cell lists,
# evidence), 6-8% of the molecule's build in glibc's allocator (docs/ctm.md).
pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Developer aid: leave out sources matching a regex (e.g. a module someone is rewriting).
set(CATOPTRIC_SKIP "" CACHE STRING "Regex of source paths to leave out of the build")

# One static library per folder (docs/architecture.md), linked as a one-way graph: each module
# names the modules it uses. Globs recurse, so a file in a subfolder cannot drop out of the build.
function(catoptric_module name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*_test\\.cpp$")
  if(CATOPTRIC_SKIP)
    list(FILTER sources EXCLUDE REGEX "${CATOPTRIC_SKIP}")
  endif()
  add_library(catoptric_${name} STATIC ${sources})
  target_link_libraries(catoptric_${name} PUBLIC ${ARGN})
endfunction()

find_library(HPDF_LIBRARY NAMES hpdf REQUIRED)
find_path(HPDF_INCLUDE_DIR hpdf.h REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg)
# qpdf's library adds the function shadings Cairo cannot write to the pdf driver's file.
pkg_check_modules(QPDF REQUIRED IMPORTED_TARGET libqpdf)

# The engine (src/): it never sees drivers/.
catoptric_module(core     src/core     glm::glm Threads::Threads TBB::tbb)
target_include_directories(catoptric_core PUBLIC src)
catoptric_module(io       src/io       catoptric_core)
catoptric_module(scene    src/scene    catoptric_core nlohmann_json::nlohmann_json)
catoptric_module(forest   src/forest   catoptric_io ZLIB::ZLIB)
catoptric_module(raster   src/raster   catoptric_scene catoptric_forest PNG::PNG)
catoptric_module(reflect  src/reflect  catoptric_scene)
catoptric_module(contour  src/contour  catoptric_scene)
catoptric_module(region   src/region   catoptric_contour catoptric_raster ${POLYCLIPPING_LIBRARY})
catoptric_module(methods  src/methods  catoptric_region catoptric_forest catoptric_raster)
catoptric_module(report   src/report   catoptric_methods catoptric_import)
catoptric_module(import   src/import   catoptric_scene ZLIB::ZLIB)
target_include_directories(catoptric_import SYSTEM PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})

# Output drivers: they see only the forest (src/forest), the shared rasteriser (src/raster) and
# the output file (src/io). libcups writes PWG Raster; libqpdf adds the PDF function shadings.
find_library(CUPS_LIBRARY NAMES cups REQUIRED)
find_path(CUPS_INCLUDE_DIR cups/raster.h REQUIRED)
# The pwg driver loads libcups when it first writes (dlopen), not with the program.
catoptric_module(drivers  drivers      catoptric_forest catoptric_raster PkgConfig::CAIRO PkgConfig::QPDF ${HPDF_LIBRARY}
                 ${CMAKE_DL_LIBS})
target_include_directories(catoptric_drivers PUBLIC drivers ${HPDF_INCLUDE_DIR} ${CUPS_INCLUDE_DIR})

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(catoptric ${CLI_SOURCES})
target_include_directories(catoptric PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(catoptric PRIVATE catoptric_methods catoptric_report catoptric_reflect catoptric_import catoptric_drivers
                      CLI11::CLI11 PkgConfig::JEMALLOC)

# The independent oracle (tests/oracle/): its own scene reader, tracer and sampler; the tests
# and the contour benchmark use it.
file(GLOB ORACLE_SOURCES CONFIGURE_DEPENDS tests/oracle/*.cpp)
list(FILTER ORACLE_SOURCES EXCLUDE REGEX ".*_test\\.cpp$")

if(CATOPTRIC_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  # CGAL's exact Boolean operations are the oracle for the CTM's polygon clipping.
  find_package(CGAL REQUIRED)
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp src/*_test.cpp drivers/*_test.cpp)
  if(CATOPTRIC_SKIP)
    list(FILTER TEST_SOURCES EXCLUDE REGEX "${CATOPTRIC_SKIP}")
  endif()
  add_executable(catoptric_tests ${TEST_SOURCES} ${ORACLE_SOURCES} tests/test_support.cpp
    tests/reference_cache.cpp tests/picture_check.cpp tests/fixtures/forest_fixtures.cpp)
  target_include_directories(catoptric_tests PRIVATE tests)
  # The forest fuzzer's structure-aware mutator, tested against the reader (tests/fuzz).
  target_sources(catoptric_tests PRIVATE fuzz/cpf_mutator.cpp)
  target_include_directories(catoptric_tests PRIVATE fuzz)
  # libcups also reads PWG Raster in the pwg driver's tests.
  target_link_libraries(catoptric_tests PRIVATE ${CUPS_LIBRARY})
  target_link_libraries(catoptric_tests PRIVATE catoptric_methods catoptric_report catoptric_reflect catoptric_import catoptric_drivers GTest::gtest_main GTest::gmock CGAL::CGAL PkgConfig::JEMALLOC)
  target_compile_definitions(catoptric_tests PRIVATE
    CATOPTRIC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CATOPTRIC_BINARY="$<TARGET_FILE:catoptric>"
    CATOPTRIC_TEST_CACHE_DIR="${CMAKE_BINARY_DIR}/test-cache")
  add_dependencies(catoptric_tests catoptric)
  # The layout rules of docs/architecture.md (no engine include of drivers/, no folder cycles,
  # file and function sizes).
  add_test(NAME layout_check COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check-layout.py --sizes)
  # A short libFuzzer run of both targets (its own clang build in build-fuzz). Skipped (77)
  # without clang, except under CI=true, where that fails. Its first build takes minutes on 2
  # cores, so it is started first (COST) and given time.
  add_test(NAME fuzz_smoke COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz-smoke.sh)
  set_tests_properties(fuzz_smoke PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77 COST 100000)
  # The reference pictures (tests/reference_cache.hpp) are rendered once per ctest run: this
  # fixture empties their cache before the first test that needs it.
  add_test(NAME reference_cache_reset COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/test-cache)
  set_tests_properties(reference_cache_reset PROPERTIES FIXTURES_SETUP reference_cache)
  include(GoogleTest)
  gtest_discover_tests(catoptric_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED reference_cache)
endif()

if(CATOPTRIC_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(catoptric_bench ${BENCH_SOURCES} ${ORACLE_SOURCES} tests/fixtures/forest_fixtures.cpp)
  target_include_directories(catoptric_bench PRIVATE tests)
  target_link_libraries(catoptric_bench PRIVATE catoptric_methods catoptric_reflect catoptric_drivers catoptric_import benchmark::benchmark PkgConfig::JEMALLOC)
  target_compile_definitions(catoptric_bench PRIVATE CATOPTRIC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# libFuzzer targets, each compiled from the few sources it needs (so a sanitizer build stays
# fast): the .cpf reader and the scene parser. scripts/fuzz.sh builds (scripts/fuzz-build.sh)
# and runs one, scripts/fuzz-smoke.sh all briefly, scripts/fuzz-coverage.sh measures their
# coverage (a build with CATOPTRIC_FUZZ_SANITIZERS empty and CATOPTRIC_FUZZ_COVERAGE=ON).
if(CATOPTRIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CATOPTRIC_FUZZ needs clang (CXX=clang++)")
  endif()
  set(CATOPTRIC_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzz targets (may be empty)")
  option(CATOPTRIC_FUZZ_COVERAGE "Source-based coverage (llvm-cov) in the fuzz targets" OFF)
  set(SANITIZE_FLAGS -gline-tables-only -O1)  # line tables are all stack traces need
  if(CATOPTRIC_FUZZ_SANITIZERS)
    list(APPEND SANITIZE_FLAGS -fsanitize=${CATOPTRIC_FUZZ_SANITIZERS} -fno-sanitize-recover=all)
  endif()
  set(FUZZ_FLAGS -fsanitize=fuzzer ${SANITIZE_FLAGS})
  if(CATOPTRIC_FUZZ_COVERAGE)
    list(APPEND FUZZ_FLAGS -fprofile-instr-generate -fcoverage-mapping)
  endif()
  file(GLOB_RECURSE FOREST_SOURCES src/forest/*.cpp)
  # The structure-aware mutator is not instrumented: its code is not what is being covered.
  add_library(cpf_mutator OBJECT fuzz/cpf_mutator.cpp)
  target_include_directories(cpf_mutator PRIVATE src)
  target_compile_options(cpf_mutator PRIVATE ${SANITIZE_FLAGS})
  # forest_fuzz: the .cpf reader, and what `catoptric draw` does with what it accepts (every
  # driver). fuzz_smoke leaves the drivers out (CATOPTRIC_FUZZ_DRAW=OFF): compiled with the
  # sanitizers they would double its build time.
  option(CATOPTRIC_FUZZ_DRAW "forest_fuzz also draws what the reader accepts through every driver" ON)
  set(FUZZ_DRAW_SOURCES)
  if(CATOPTRIC_FUZZ_DRAW)
    file(GLOB_RECURSE FUZZ_DRAW_SOURCES drivers/*.cpp)
    list(FILTER FUZZ_DRAW_SOURCES EXCLUDE REGEX ".*_test\\.cpp$")
    list(APPEND FUZZ_DRAW_SOURCES src/raster/band_render.cpp src/core/progress.cpp)
  endif()
  # The reader decodes records on worker threads (core/parallel_for, on TBB).
  add_executable(forest_fuzz fuzz/forest_fuzz.cpp ${FOREST_SOURCES} ${FUZZ_DRAW_SOURCES} src/io/output_file.cpp
    src/raster/coverage_raster.cpp src/raster/sample_rows.cpp src/raster/flatten.cpp src/core/parallel_for.cpp $<TARGET_OBJECTS:cpf_mutator>)
  target_link_libraries(forest_fuzz PRIVATE TBB::tbb Threads::Threads)
  if(CATOPTRIC_FUZZ_DRAW)
    target_compile_definitions(forest_fuzz PRIVATE CATOPTRIC_FUZZ_DRAW)
    target_include_directories(forest_fuzz PRIVATE drivers ${HPDF_INCLUDE_DIR})
    target_link_libraries(forest_fuzz PRIVATE PNG::PNG PkgConfig::CAIRO PkgConfig::QPDF ${HPDF_LIBRARY} ${CUPS_LIBRARY})
    # qpdf 11's JSON (a vector of an incomplete type, like gemmi's CIF document below) does not
    # compile with clang 14 and libstdc++ 12 in C++20 mode; the one file that includes qpdf is
    # C++17-clean. Only in this (clang, fuzz) tree: the gcc build compiles it as C++20.
    set_source_files_properties(drivers/pdf/function_shadings.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
  endif()
  add_executable(scene_fuzz fuzz/scene_fuzz.cpp src/scene/scene_load.cpp src/scene/scene.cpp)
  add_executable(structure_fuzz fuzz/structure_fuzz.cpp src/import/structure_read.cpp src/import/gzip_input.cpp src/import/gemmi_reader.cpp
    src/import/small_molecule_readers.cpp src/import/elements.cpp src/import/bonds.cpp src/import/cell_grid.cpp)
  target_include_directories(structure_fuzz SYSTEM PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
  target_link_libraries(structure_fuzz PRIVATE glm::glm ZLIB::ZLIB)
  # gemmi 0.5.7's CIF document (a vector of an incomplete type) does not compile with clang 14 and
  # libstdc++ 12 in C++20 mode; the readers are C++17-clean, so the target is built as C++17.
  # In C++17 a left shift of a negative value is undefined (C++20 defines it), and gemmi's
  # ialpha4_id shifts signed chars of bytes >= 0x80: not ours to fix, so not checked here.
  set_target_properties(structure_fuzz PROPERTIES CXX_STANDARD 17)
  foreach(t forest_fuzz scene_fuzz structure_fuzz)
    target_include_directories(${t} PRIVATE src)
    target_compile_options(${t} PRIVATE ${FUZZ_FLAGS})
    target_link_options(${t} PRIVATE ${FUZZ_FLAGS})
  endforeach()
  target_link_libraries(forest_fuzz PRIVATE ZLIB::ZLIB)
  target_compile_options(structure_fuzz PRIVATE -fno-sanitize=shift-base)  # after FUZZ_FLAGS
  target_link_libraries(scene_fuzz PRIVATE nlohmann_json::nlohmann_json glm::glm)
endif()
