cmake_minimum_required(VERSION 3.25)
# The one place the version is set: the program's --version, the C API's
# brownout_version(), the package's version file and brownout.pc read it.
project(brownout LANGUAGES C CXX VERSION 0.2.0)

# Release by default: the renderer and the wake are hot loops.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BROWNOUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BROWNOUT_TESTS "Build the tests" ON)
option(BROWNOUT_BENCHMARKS "Build the benchmarks" ON)
option(BROWNOUT_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(BROWNOUT_MPI "Distribute sweeps and renders over MPI when MPI is installed" ON)

add_compile_options(-Wall -Wextra)
if(BROWNOUT_SANITIZE OR BROWNOUT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BROWNOUT_FUZZ)
  # Every library instrumented for coverage; the fuzz targets add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
if(BROWNOUT_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

# Install layout (bin/, lib/, include/, share/): the program and the library
# find their data relative to it (tools/scene/data_dirs.h).
include(GNUInstallDirs)

add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(capi)
include(cmake/install.cmake)

if(BROWNOUT_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(BROWNOUT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(BROWNOUT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
