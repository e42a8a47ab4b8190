# The example C host (host.c), built against an installed brownout:
#   cmake -S examples -B build-host -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-host && build-host/host --frame frame.ppm
cmake_minimum_required(VERSION 3.25)
project(brownout_host_example LANGUAGES C)

find_package(brownout 0.2 REQUIRED COMPONENTS c)

add_executable(host host.c)
set_target_properties(host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(host PRIVATE -Wall -Wextra -Werror)
target_link_libraries(host PRIVATE brownout::brownout m)
