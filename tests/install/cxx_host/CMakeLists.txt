# A C++ host of the installed brownout::physics and brownout::render, built
# by the install test to check that the package's C++ targets carry their
# headers, include paths and link dependencies.
cmake_minimum_required(VERSION 3.25)
project(brownout_cxx_host LANGUAGES CXX)

find_package(brownout 0.2 REQUIRED COMPONENTS render)

add_executable(cxx_host cxx_host.cpp)
target_compile_features(cxx_host PRIVATE cxx_std_20)
target_link_libraries(cxx_host PRIVATE brownout::render brownout::physics)
