# libbrownout: the C API (brownout.h) over the physics, the scene reader and
# the off-screen renderer, which it carries inside (linked statically), so a
# host needs nothing of brownout's but this library and its data.

# The static libraries go inside this shared one, so their code must be
# position independent; without semantic interposition the compiler still
# inlines across functions as it does for the program.
set_target_properties(brownout_physics brownout_render brownout_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(library brownout_physics brownout_render brownout_io)
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

add_library(brownout_c SHARED
  model.cpp
  renderer.cpp
  state.cpp
  status.cpp
)
# Before 1.0 a minor release may change the API (semantic versioning), so
# the soname follows MAJOR.MINOR until then and MAJOR after.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(brownout_soversion "0.${PROJECT_VERSION_MINOR}")
else()
  set(brownout_soversion "${PROJECT_VERSION_MAJOR}")
endif()
set_target_properties(brownout_c PROPERTIES
  OUTPUT_NAME brownout
  VERSION ${PROJECT_VERSION}
  SOVERSION ${brownout_soversion}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  PUBLIC_HEADER "${CMAKE_CURRENT_SOURCE_DIR}/brownout.h;${PROJECT_BINARY_DIR}/include/brownout_version.h")
configure_file(brownout_version.h.in ${PROJECT_BINARY_DIR}/include/brownout_version.h @ONLY)
target_include_directories(brownout_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(brownout_c PRIVATE brownout_io)
# Only the brownout_* functions are exported (brownout.map): the C++ inside,
# the static libraries' and the standard library's templates, stays
# private, so it cannot clash with a host's.
target_link_options(brownout_c PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/brownout.map"
  "LINKER:--exclude-libs,ALL")
set_target_properties(brownout_c PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/brownout.map)
# Every symbol resolved when the library is linked, not when a host loads
# it; except under the sanitizers, whose runtime clang leaves to the
# executable.
if(NOT BROWNOUT_SANITIZE AND NOT BROWNOUT_FUZZ)
  target_link_options(brownout_c PRIVATE "LINKER:--no-undefined")
endif()

# The version header alone, for the program's --version.
add_library(brownout_version INTERFACE)
target_include_directories(brownout_version INTERFACE ${PROJECT_BINARY_DIR}/include)
