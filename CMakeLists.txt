cmake_minimum_required(VERSION 3.25)
project(rigscope VERSION 0.1.0 LANGUAGES C CXX)

# Everything comes from Debian 12 packages (scripts/setup.sh installs them); nothing is
# downloaded at configure or build time.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RIGSCOPE_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(RIGSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RIGSCOPE_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(RIGSCOPE_FUZZ "Also build the libFuzzer targets (fuzz/; needs clang, see scripts/sanitized_tree.sh)" OFF)

# Warnings for the project's own code only (third_party targets keep upstream's defaults).
add_library(rigscope_warnings INTERFACE)
target_compile_options(rigscope_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor)
if(RIGSCOPE_WERROR)
  target_compile_options(rigscope_warnings INTERFACE -Werror)
endif()

find_package(glm REQUIRED)
# The solving schemes (heat, voxel): Eigen's sparse Cholesky (header-only) and Embree's ray casts.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(glfw3 REQUIRED)

add_subdirectory(third_party)
add_subdirectory(src)
if(RIGSCOPE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(RIGSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIGSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
