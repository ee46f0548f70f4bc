cmake_minimum_required(VERSION 3.16)
project(mirsplan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Planning is numeric work: an unoptimised build is 10x slower and misleads benchmarks.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ccd REQUIRED)
find_package(Qhull REQUIRED)
find_package(NLopt 2.7 REQUIRED)  # libnlopt-dev ships NLoptConfig.cmake
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Threads REQUIRED)

option(MIRSPLAN_BUILD_TESTS "Build the test suite" ON)

add_subdirectory(core)
add_subdirectory(api)
add_subdirectory(server)
add_subdirectory(clients/cli)

if(MIRSPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
