cmake_minimum_required(VERSION 3.25)
project(shearbox VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Bit-identical results whatever the compiler fuses: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# AddressSanitizer + UndefinedBehaviorSanitizer for every target (scripts/sanitize.sh; use its
# own build dir). Any report aborts the test that triggered it.
option(SHEARBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SHEARBOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)

# Provenance for summary.json and --version: the commit is taken at every build, not at configure
# time (a commit made after configuring would otherwise go on naming the old one).
set(SHEARBOX_GIT_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/build_git_commit.cpp)
set(SHEARBOX_WRITE_GIT_COMMIT ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${SHEARBOX_GIT_COMMIT_SOURCE}
    -P ${CMAKE_SOURCE_DIR}/cmake/write_git_commit.cmake)
execute_process(COMMAND ${SHEARBOX_WRITE_GIT_COMMIT})
add_custom_target(shearbox_git_commit COMMAND ${SHEARBOX_WRITE_GIT_COMMIT} BYPRODUCTS ${SHEARBOX_GIT_COMMIT_SOURCE}
                  COMMENT "shearbox: the commit being built")

# ---- The layers (README "Architecture"): one static library per folder, linked only along the
# allowed arrows. A folder's headers are visible only to the targets that link its library: each
# folder is exposed through its own include root, build/layers/<name>/<name> -> the folder, made
# PUBLIC on that folder's target, so `#include "protocol/engine.h"` in src/dem fails to compile
# (no such file) instead of linking a layer the wrong way round. tests/layering/ checks this. ----
set(SHEARBOX_LAYER_ROOT ${CMAKE_BINARY_DIR}/layers)
function(shearbox_layer name folder)  # ARGN: the libraries the layer may use
  file(MAKE_DIRECTORY ${SHEARBOX_LAYER_ROOT}/${name})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${SHEARBOX_LAYER_ROOT}/${name}/${name} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  add_library(shearbox_${name} STATIC ${sources})
  target_include_directories(shearbox_${name} PUBLIC ${SHEARBOX_LAYER_ROOT}/${name})
  target_link_libraries(shearbox_${name} PUBLIC ${ARGN})
endfunction()

#                       layer     folder           may use
shearbox_layer(scene    src/scene    Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
shearbox_layer(clump    src/clump    shearbox_scene)
shearbox_layer(core     src/core     shearbox_scene)
shearbox_layer(dem      src/dem      shearbox_core shearbox_clump OpenMP::OpenMP_CXX)
shearbox_layer(protocol src/protocol shearbox_core shearbox_clump)
shearbox_layer(report   src/report   shearbox_protocol)
target_sources(shearbox_report PRIVATE ${SHEARBOX_GIT_COMMIT_SOURCE})
add_dependencies(shearbox_report shearbox_git_commit)
target_compile_definitions(shearbox_report PRIVATE SHEARBOX_VERSION="${PROJECT_VERSION}")
shearbox_layer(study    src/study    shearbox_report shearbox_protocol)

# ---- The Bullet backend (adapters/bullet, docs/bullet.md): the only code that includes Bullet. ----
# Debian ships Bullet twice behind the same headers: bullet-float64 (its cflags carry
# BT_USE_DOUBLE_PRECISION) and the single-precision bullet. The define must match the library (a
# mismatch breaks the ABI silently; BulletEngine checks it at construction). `shearbox` links the
# double build; `shearbox-float32`, the same command, links the single one (`shearbox tradeoff`
# runs it). The two cannot share a process, but only adapters/bullet differs between them.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(BULLET_FLOAT32 IMPORTED_TARGET bullet)
shearbox_layer(bullet   adapters/bullet shearbox_core)
target_link_libraries(shearbox_bullet PRIVATE PkgConfig::BULLET)

# ---- The LIGGGHTS backend (adapters/liggghts, docs/liggghts.md): writes a LIGGGHTS deck and runs
# Debian's `liggghts` as a separate process. It links no LIGGGHTS code (GPL at arm's length). Unlike
# Bullet it is not an in-process engine: the deck runs the whole protocol, so the layer sits beside
# the protocol and uses the report's writers for the same outputs (README "Architecture"). ----
shearbox_layer(liggghts adapters/liggghts shearbox_report shearbox_protocol)
target_compile_definitions(shearbox_liggghts PRIVATE SHEARBOX_VERSION="${PROJECT_VERSION}")

# The command's sources, compiled once for both executables (they include no Bullet header, only
# the adapter's): the one layer that sees every other.
file(GLOB SHEARBOX_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_library(shearbox_cli OBJECT ${SHEARBOX_CLI_SOURCES})
file(MAKE_DIRECTORY ${SHEARBOX_LAYER_ROOT}/cli)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/cli ${SHEARBOX_LAYER_ROOT}/cli/cli SYMBOLIC)
target_include_directories(shearbox_cli PUBLIC ${SHEARBOX_LAYER_ROOT}/cli ${SHEARBOX_LAYER_ROOT}/bullet)
target_link_libraries(shearbox_cli PUBLIC shearbox_study shearbox_dem shearbox_liggghts CLI11::CLI11)
target_compile_definitions(shearbox_cli PRIVATE SHEARBOX_VERSION="${PROJECT_VERSION}")
add_executable(shearbox $<TARGET_OBJECTS:shearbox_cli>)
target_link_libraries(shearbox PRIVATE shearbox_cli shearbox_bullet)

if(BULLET_FLOAT32_FOUND)
  get_target_property(SHEARBOX_BULLET_SOURCES shearbox_bullet SOURCES)
  add_library(shearbox_bullet_float32 STATIC ${SHEARBOX_BULLET_SOURCES})
  target_include_directories(shearbox_bullet_float32 PUBLIC ${SHEARBOX_LAYER_ROOT}/bullet)
  target_link_libraries(shearbox_bullet_float32 PUBLIC shearbox_core PRIVATE PkgConfig::BULLET_FLOAT32)
  add_executable(shearbox-float32 $<TARGET_OBJECTS:shearbox_cli>)
  target_link_libraries(shearbox-float32 PRIVATE shearbox_cli shearbox_bullet_float32)
endif()

enable_testing()
include(GoogleTest)
file(GLOB SHEARBOX_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp)
list(FILTER SHEARBOX_TEST_SOURCES EXCLUDE REGEX "liggghts_(run|elementary)_test\\.cpp$")
add_executable(shearbox_tests ${SHEARBOX_TEST_SOURCES})
target_link_libraries(shearbox_tests PRIVATE shearbox_study shearbox_dem shearbox_bullet shearbox_liggghts GTest::gtest GTest::gtest_main)
target_compile_definitions(shearbox_tests PRIVATE
  SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHEARBOX_EXECUTABLE="$<TARGET_FILE:shearbox>")
add_dependencies(shearbox_tests shearbox)
if(TARGET shearbox-float32)
  target_compile_definitions(shearbox_tests PRIVATE SHEARBOX_FLOAT32_EXECUTABLE="$<TARGET_FILE:shearbox-float32>")
  add_dependencies(shearbox_tests shearbox-float32)
endif()
gtest_discover_tests(shearbox_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# ---- Layering: a wrong include fails the build. Each case compiles tests/layering/include_header.cpp
# in the place of one layer (linked to that layer's library only), on demand, from ctest: an
# allowed include must compile, a forbidden one must fail with "No such file". ----
function(shearbox_layering_case name layer header expect)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL tests/layering/include_header.cpp)
  target_link_libraries(layering_${name} PRIVATE shearbox_${layer})
  target_compile_definitions(layering_${name} PRIVATE SHEARBOX_LAYERING_HEADER="${header}")
  add_test(NAME Layering.${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${name})
  if(expect STREQUAL "forbidden")
    set_tests_properties(Layering.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${header}: No such file or directory")
  endif()
  set_tests_properties(Layering.${name} PROPERTIES LABELS unit RESOURCE_LOCK shearbox_build_tree)
endfunction()
shearbox_layering_case(DemSeesTheCore               dem      core/engine.h             allowed)
shearbox_layering_case(DemCannotIncludeTheProtocol  dem      protocol/direct_shear.h   forbidden)
shearbox_layering_case(CoreCannotIncludeTheDem      core     dem/dem_engine.h          forbidden)
shearbox_layering_case(BulletSeesTheCore            bullet   core/contact_parameters.h allowed)
shearbox_layering_case(BulletCannotIncludeTheDem    bullet   dem/dem_model.h           forbidden)
shearbox_layering_case(ProtocolSeesTheCore          protocol core/engine.h             allowed)
shearbox_layering_case(ProtocolCannotIncludeTheDem  protocol dem/dem_engine.h          forbidden)
shearbox_layering_case(ReportCannotIncludeTheDem    report   dem/dem_engine.h          forbidden)
shearbox_layering_case(ReportCannotIncludeTheStudy  report   study/study_spec.h        forbidden)
shearbox_layering_case(StudySeesTheReport           study    report/run_outcome.h      allowed)
shearbox_layering_case(StudyCannotIncludeTheCli     study    cli/commands.h            forbidden)
shearbox_layering_case(StudyCannotIncludeTheDem     study    dem/dem_engine.h          forbidden)
shearbox_layering_case(LiggghtsSeesTheCore          liggghts core/time_step.h          allowed)
shearbox_layering_case(LiggghtsCannotIncludeTheDem  liggghts dem/dem_engine.h          forbidden)

# The LIGGGHTS runs (tests/liggghts_run_test.cpp, about 30 s each; tests/liggghts_elementary_test.cpp,
# the elementary cases as decks): their own executable, so they carry the `slow` label too. They
# need Debian's liggghts (scripts/setup.sh installs it).
set(SHEARBOX_LIGGGHTS_TEST_SOURCES tests/liggghts_run_test.cpp tests/liggghts_elementary_test.cpp)
add_executable(shearbox_liggghts_tests ${SHEARBOX_LIGGGHTS_TEST_SOURCES})
target_link_libraries(shearbox_liggghts_tests PRIVATE shearbox_liggghts GTest::gtest GTest::gtest_main)
target_compile_definitions(shearbox_liggghts_tests PRIVATE
  SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHEARBOX_EXECUTABLE="$<TARGET_FILE:shearbox>")
add_dependencies(shearbox_liggghts_tests shearbox)
gtest_add_tests(TARGET shearbox_liggghts_tests SOURCES ${SHEARBOX_LIGGGHTS_TEST_SOURCES} TEST_LIST SHEARBOX_LIGGGHTS_TESTS)
set_tests_properties(${SHEARBOX_LIGGGHTS_TESTS} PROPERTIES LABELS "unit;slow" TIMEOUT 900)

file(GLOB SHEARBOX_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(SHEARBOX_BENCH_SOURCES)
  add_executable(shearbox_bench ${SHEARBOX_BENCH_SOURCES})
  target_link_libraries(shearbox_bench PRIVATE shearbox_report shearbox_dem shearbox_bullet benchmark::benchmark)
  target_compile_definitions(shearbox_bench PRIVATE SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
# The speed figures of issue 17 against LIGGGHTS, a plain program (bench/README.md).
add_executable(shearbox_speed bench/speed/speed_bench.cpp)
target_link_libraries(shearbox_speed PRIVATE shearbox_protocol shearbox_dem)
target_compile_definitions(shearbox_speed PRIVATE SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(shearbox_speed PRIVATE bench)  # pour_world.h, shared with shearbox_bench

# ---- MPI for `shearbox sweep` under mpirun (issue 7): optional; without it a sweep runs on one machine. ----
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(shearbox_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(shearbox_study PRIVATE SHEARBOX_HAVE_MPI=1)  # study/sweep.cpp
  if(MPIEXEC_EXECUTABLE)
    # tests/sweep_test.cpp then also sweeps a tiny study on two ranks.
    target_compile_definitions(shearbox_tests PRIVATE SHEARBOX_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()
