# cohbench — verification test-bench for moderately cohesive particle flows.
# Targets (see docs/build.md):
#   cohbench_lib   static library libcohbench.a (everything in src/ except src/cli)
#   cohbench_cases object library: every verification/<ID>/case.cpp (self-registering)
#   cohbench       the CLI executable (output name "cohbench")
#   cohbench_unit  GoogleTest unit tests (tests/*.cpp)
#   bench_<name>   one per benchmarks/<name>.cpp (Google Benchmark), label "benchmark"
cmake_minimum_required(VERSION 3.25)
project(cohbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(COHBENCH_WERROR "Treat warnings as errors" OFF)
option(COHBENCH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(COHBENCH_BENCHMARKS "Build the benchmarks" ON)
option(COHBENCH_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(COHBENCH_OPENMP "Use OpenMP in the DEM engine" ON)

# ccache (optional): many build trees of the same sources share compiled objects.
find_program(COHBENCH_CCACHE ccache)
if(COHBENCH_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${COHBENCH_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(COHBENCH_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 at -O2/-O3 reports -Wrestrict falsely inside libstdc++ for std::string concatenation
# (GCC bugs 105329 and 105651, fixed in GCC 13). The warning points into <bits/char_traits.h>, not
# at our code, so it is switched off for that compiler only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(COHBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC documents that -fsanitize=address can cause false -Wmaybe-uninitialized warnings; GCC 12
  # emits them inside libstdc++'s <regex> (GCC PR 105562). Kept as warnings, not errors, here only.
  add_compile_options(-Wno-error=maybe-uninitialized)
endif()

# ---- dependencies (Debian 12 packages; ./cohbench installs them) ----------
macro(cohbench_require pkg hint)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "cohbench: ${pkg} not found. Install it with: apt-get install ${hint}  (or run ./cohbench, which does)")
  endif()
endmacro()
find_package(Eigen3 3.4 QUIET NO_MODULE)
cohbench_require(Eigen3 libeigen3-dev)
find_package(GSL QUIET)
cohbench_require(GSL libgsl-dev)
find_package(Boost 1.74 QUIET COMPONENTS program_options)
cohbench_require(Boost "libboost-dev libboost-program-options-dev")
find_package(nlohmann_json 3.11 QUIET)
cohbench_require(nlohmann_json nlohmann-json3-dev)
find_package(toml11 QUIET)
cohbench_require(toml11 libtoml11-dev)
# FFTW 3 (the gas pressure solve's FFT preconditioner): Debian ships its pkg-config file, not a
# CMake package.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
cohbench_require(FFTW3 libfftw3-dev)
if(COHBENCH_OPENMP)
  find_package(OpenMP QUIET)
endif()
if(NOT OpenMP_CXX_FOUND)
  add_compile_options(-Wno-unknown-pragmas)  # serial build: `#pragma omp` lines are inert by design
endif()

# The commit that provenance lines and `--version` report is written at build time into one
# generated source (build_commit()), so it is never stale after a commit and a commit recompiles
# one file, not every translation unit (which a -D definition would).
set(COHBENCH_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(cohbench_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${COHBENCH_COMMIT_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_commit.cmake
  BYPRODUCTS ${COHBENCH_COMMIT_SOURCE}
  COMMENT "Checking the git commit" VERBATIM)

# ---- fuzz-only build (clang + libFuzzer) ----------------------------------
if(COHBENCH_FUZZ)
  # One libFuzzer target per reader a user's file goes through (docs/developing.md, "Fuzzing"):
  #   fuzz_scene       scene TOML and --set KEY=VALUE (src/scene)
  #   fuzz_table       CSV tables and the continuum-inputs table (core/table, continuum/inputs_table)
  #   fuzz_compare     `compare`: two tables through compare_tables (core/table)
  #   fuzz_checkpoint  JSON reading layer, checkpoint engine state, stats.json (core/json_read,
  #                    dem/checkpoint, extraction/replicate_stats)
  # Seed corpora: fuzz/corpus/<name without fuzz_>/.
  set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  file(GLOB FUZZ_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
  add_library(fuzz_core STATIC ${FUZZ_CORE_SOURCES} ${COHBENCH_COMMIT_SOURCE})
  add_dependencies(fuzz_core cohbench_commit)
  target_include_directories(fuzz_core PUBLIC src)
  target_compile_options(fuzz_core PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  target_link_libraries(fuzz_core PUBLIC nlohmann_json::nlohmann_json)
  file(GLOB FUZZ_SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp)
  set(FUZZ_TARGETS scene table compare checkpoint)
  set(FUZZ_EXTRA_scene ${FUZZ_SCENE_SOURCES})
  set(FUZZ_EXTRA_table src/continuum/inputs_table.cpp)
  set(FUZZ_EXTRA_compare "")
  set(FUZZ_EXTRA_checkpoint src/dem/checkpoint.cpp src/extraction/replicate_stats.cpp)
  enable_testing()
  foreach(t IN LISTS FUZZ_TARGETS)
    add_executable(fuzz_${t} fuzz/fuzz_${t}.cpp ${FUZZ_EXTRA_${t}})
    target_compile_options(fuzz_${t} PRIVATE ${FUZZ_FLAGS})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${t} PRIVATE fuzz_core toml11::toml11 Eigen3::Eigen)
    # The long run: 1e6 inputs per target from the committed seeds (label fuzz-long, also long,
    # so a plain ctest leaves it out). New inputs go to build/fuzz/corpus/<t>, crashes to
    # build/fuzz/crash-<t>-*; any sanitizer report or failed property fails the test.
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/corpus/${t})
    add_test(NAME fuzz_long_${t}
             COMMAND fuzz_${t} -runs=1000000 -seed=1 -print_final_stats=1 -close_fd_mask=3
                     -artifact_prefix=${CMAKE_BINARY_DIR}/crash-${t}-
                     ${CMAKE_BINARY_DIR}/corpus/${t} ${CMAKE_SOURCE_DIR}/fuzz/corpus/${t})
    set_tests_properties(fuzz_long_${t} PROPERTIES LABELS "fuzz-long;long" TIMEOUT 7200)
  endforeach()
  return()
endif()

# ---- the library ----------------------------------------------------------
file(GLOB_RECURSE LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER LIB_SOURCES EXCLUDE REGEX "/src/cli/")
# The figure style: scripts/gnuplot/cohbench-style.gp, compiled in for the gnuplot scripts that
# cohbench writes (core/gnuplot_style.h); editing the file re-runs this configure step.
set(COHBENCH_STYLE_GP ${CMAKE_SOURCE_DIR}/scripts/gnuplot/cohbench-style.gp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${COHBENCH_STYLE_GP})
file(READ ${COHBENCH_STYLE_GP} COHBENCH_GNUPLOT_STYLE)
configure_file(cmake/gnuplot_style.cpp.in ${CMAKE_BINARY_DIR}/generated/gnuplot_style.cpp @ONLY)
add_library(cohbench_lib STATIC ${LIB_SOURCES} ${COHBENCH_COMMIT_SOURCE}
            ${CMAKE_BINARY_DIR}/generated/gnuplot_style.cpp)
add_dependencies(cohbench_lib cohbench_commit)
set_target_properties(cohbench_lib PROPERTIES OUTPUT_NAME cohbench)
target_include_directories(cohbench_lib PUBLIC src)
target_compile_definitions(cohbench_lib PUBLIC
  COHBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(cohbench_lib PUBLIC Eigen3::Eigen GSL::gsl Boost::headers
                      nlohmann_json::nlohmann_json toml11::toml11 PkgConfig::FFTW3)
# Eigen would otherwise run its sparse matrix-vector products on every OpenMP thread whatever
# --threads says, and the idle thread spins between them: a riser-dem run with --threads 1
# burned 1.4 cores (28 % of its samples in libgomp's spin loop, perf, build 023bd1d), stealing
# from the run on the other core. The gas solve is serial by design (docs/theory-riser-dem.md
# section 6); the DEM engine's own threads are unaffected.
target_compile_definitions(cohbench_lib PUBLIC EIGEN_DONT_PARALLELIZE)
if(OpenMP_CXX_FOUND)
  target_link_libraries(cohbench_lib PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(cohbench_lib PUBLIC COHBENCH_HAVE_OPENMP=1)
endif()

# ---- verification cases (self-registering, linked as objects) -------------
file(GLOB CASE_SOURCES CONFIGURE_DEPENDS verification/*/*.cpp)
add_library(cohbench_cases OBJECT ${CASE_SOURCES})
target_link_libraries(cohbench_cases PUBLIC cohbench_lib)

# ---- the CLI --------------------------------------------------------------
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(cohbench_cli ${CLI_SOURCES} $<TARGET_OBJECTS:cohbench_cases>)
set_target_properties(cohbench_cli PROPERTIES OUTPUT_NAME cohbench)
target_link_libraries(cohbench_cli PRIVATE cohbench_lib Boost::program_options)

# ---- tests ----------------------------------------------------------------
enable_testing()
find_package(GTest QUIET)
cohbench_require(GTest libgtest-dev)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(cohbench_unit ${TEST_SOURCES})
target_link_libraries(cohbench_unit PRIVATE cohbench_lib GTest::gtest_main)
target_compile_definitions(cohbench_unit PRIVATE COHBENCH_CLI_PATH="$<TARGET_FILE:cohbench_cli>")
add_dependencies(cohbench_unit cohbench_cli)
include(GoogleTest)
gtest_discover_tests(cohbench_unit PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Every verification case is also a CTest test (label "verification"), run at --quick depth
# through the same runner as `cohbench verify`.  A case folder may hold a file LABELS with extra
# labels (e.g. "long").
file(GLOB CASE_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/verification/V-*)
foreach(dir ${CASE_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/case.cpp)
    get_filename_component(dirname ${dir} NAME)
    string(REGEX MATCH "^V-[A-Z][A-Z0-9]*-[0-9]+" case_id ${dirname})
    set(labels verification)
    if(EXISTS ${dir}/LABELS)
      file(STRINGS ${dir}/LABELS extra)
      list(APPEND labels ${extra})
    endif()
    add_test(NAME ${case_id}
             COMMAND cohbench_cli verify --quick --no-plots --filter "^${case_id}$"
                     --out ${CMAKE_BINARY_DIR}/ctest-verify/${case_id})
    set_tests_properties(${case_id} PROPERTIES LABELS "${labels}")
  endif()
endforeach()

# CLI contract tests: exit codes and JSON keys (label "cli")
file(GLOB CLI_TEST_SCRIPTS CONFIGURE_DEPENDS tests/cli/*.sh)
list(FILTER CLI_TEST_SCRIPTS EXCLUDE REGEX "/lib\\.sh$")  # shared helpers, not a test
foreach(script ${CLI_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:cohbench_cli> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli)
endforeach()

# Reference-data files (label "reference"): every generator is a CTest test that regenerates its
# file into the build tree and compares it with the committed reference-data/<name>.csv
# (tests/reference/regenerate_compare.sh). Generators are found by their registration line
# (COHBENCH_REFERENCE(sym, "name", ...) with the name on the macro's first line); long ones
# (COHBENCH_REFERENCE_LONG) also get the label "long" and run with --all.
file(GLOB_RECURSE REF_GEN_SOURCES CONFIGURE_DEPENDS verification/*.cpp)
foreach(src ${REF_GEN_SOURCES})
  file(STRINGS ${src} ref_lines REGEX "^COHBENCH_REFERENCE(_LONG)?\\([A-Za-z0-9_]+, *\"[^\"]+\"")
  foreach(line ${ref_lines})
    string(REGEX MATCH "^COHBENCH_REFERENCE(_LONG)?\\([A-Za-z0-9_]+, *\"([^\"]+)\"" _ "${line}")
    set(ref_name "${CMAKE_MATCH_2}")
    if(CMAKE_MATCH_1)
      set(ref_labels "reference;long")
      set(ref_all --all)
    else()
      set(ref_labels reference)
      set(ref_all "")
    endif()
    add_test(NAME reference_${ref_name}
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/reference/regenerate_compare.sh $<TARGET_FILE:cohbench_cli>
                     ${CMAKE_SOURCE_DIR} ${ref_name} ${CMAKE_BINARY_DIR}/ctest-reference ${ref_all})
    set_tests_properties(reference_${ref_name} PROPERTIES LABELS "${ref_labels}")
  endforeach()
endforeach()

# ---- benchmarks -----------------------------------------------------------
if(COHBENCH_BENCHMARKS)
  find_package(benchmark QUIET)
  cohbench_require(benchmark libbenchmark-dev)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS benchmarks/*.cpp)
  foreach(src ${BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_link_libraries(bench_${name} PRIVATE cohbench_lib benchmark::benchmark)
  endforeach()
endif()
