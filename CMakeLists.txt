cmake_minimum_required(VERSION 3.16)
project(mirsplan VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Planning is numeric work: an unoptimised build is 10x slower and misleads benchmarks.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIRSPLAN_BUILD_SERVER "Build mirsplan-server (needs cpp-httplib, spdlog, SQLite)" ON)
option(MIRSPLAN_BUILD_CLI "Build the mirsplan command" ON)
option(MIRSPLAN_BUILD_WEB "Build the web UI that mirsplan-server serves at / (needs npm)" ON)
option(MIRSPLAN_BUILD_TESTS "Build the test suite (needs the server and the CLI)" ON)
option(MIRSPLAN_WERROR "Treat compiler warnings as errors" OFF)
option(MIRSPLAN_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; see tests/fuzz/run.sh)" OFF)
set(MIRSPLAN_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")

# ccache, when installed (docker/install-deps.sh installs it): a rebuild of
# unchanged sources, in this clone or a fresh one elsewhere, is a cache hit.
# Paths under the source tree are hashed relative to it (CCACHE_BASEDIR), and
# the working directory is left out of the hash (CCACHE_NOHASHDIR), which
# ccache's manual asks for when -g builds in other folders are to share hits.
option(MIRSPLAN_CCACHE "Compile through ccache when it is installed" ON)
find_program(MIRSPLAN_CCACHE_PROGRAM ccache)
if(MIRSPLAN_CCACHE AND MIRSPLAN_CCACHE_PROGRAM)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
               ${MIRSPLAN_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()

add_compile_options(-Wall -Wextra)
if(MIRSPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(MIRSPLAN_SANITIZE)
  if(NOT MIRSPLAN_SANITIZE MATCHES "^(address|undefined|address,undefined|undefined,address|thread)$")
    message(FATAL_ERROR "MIRSPLAN_SANITIZE must be address,undefined or thread, not '${MIRSPLAN_SANITIZE}'")
  endif()
  add_compile_options(-fsanitize=${MIRSPLAN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND MIRSPLAN_SANITIZE MATCHES "address")
    # GCC's manual warns that sanitizers raise false -Wmaybe-uninitialized
    # warnings; GCC 12 with ASan gives them inside libstdc++'s <regex>, which
    # -Werror would turn into errors. The unsanitized build still warns.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=${MIRSPLAN_SANITIZE})
endif()

if(MIRSPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR MIRSPLAN_SANITIZE)
    message(FATAL_ERROR "MIRSPLAN_FUZZ needs clang (CXX=clang++) and no MIRSPLAN_SANITIZE")
  endif()
  # Every library a harness links is instrumented for the fuzzer's coverage
  # and checked by ASan and UBSan; the harnesses link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ccd REQUIRED)
find_package(Qhull REQUIRED)
find_package(NLopt 2.7 REQUIRED)  # libnlopt-dev ships NLoptConfig.cmake
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
# nifticlib (libnifti2-dev): Debian's NIFTIConfig.cmake names lib/ instead of
# lib/x86_64-linux-gnu and tools that are not installed, so it cannot be used;
# the header and the two libraries are found directly.
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti)
find_library(NIFTI2_LIBRARY nifti2)
find_library(ZNZ_LIBRARY znz)
if(NOT NIFTI_INCLUDE_DIR OR NOT NIFTI2_LIBRARY OR NOT ZNZ_LIBRARY)
  message(FATAL_ERROR "nifticlib not found (nifti2_io.h, libnifti2, libznz): install libnifti2-dev")
endif()

add_subdirectory(core)
add_subdirectory(api)
if(MIRSPLAN_BUILD_SERVER)
  add_subdirectory(server)
endif()
if(MIRSPLAN_BUILD_CLI)
  add_subdirectory(clients/cli)
endif()
if(MIRSPLAN_BUILD_WEB)
  add_subdirectory(clients/web)
endif()

if(MIRSPLAN_BUILD_TESTS)
  if(NOT MIRSPLAN_BUILD_SERVER OR NOT MIRSPLAN_BUILD_CLI)
    message(FATAL_ERROR "MIRSPLAN_BUILD_TESTS needs MIRSPLAN_BUILD_SERVER and MIRSPLAN_BUILD_CLI")
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()

if(MIRSPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/install.cmake)
