# `cmake --install build --prefix P`: libbrownout (the C API), the C++
# physics and off-screen renderer libraries with their headers, the package
# files find_package(brownout) and pkg-config read, the program, and the
# data (shaders, aircraft presets, terrain, scenes) under P/share/brownout,
# where the program and the library look for it (tools/scene/data_dirs.h). Each
# rule names its component (`cmake --install build --component render`).
include(CMakePackageConfigHelpers)

set(brownout_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/brownout")
set(brownout_data_dir "${CMAKE_INSTALL_DATADIR}/brownout")

# The C API.
set_target_properties(brownout_c PROPERTIES EXPORT_NAME brownout)
install(TARGETS brownout_c EXPORT brownout-c-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT c NAMELINK_COMPONENT c
  PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT c)
install(EXPORT brownout-c-targets NAMESPACE brownout:: DESTINATION ${brownout_cmake_dir} COMPONENT c)

# The C++ libraries; their headers keep the source tree's paths
# ("physics/simulation.h") under P/include/brownout.
set_target_properties(brownout_physics PROPERTIES EXPORT_NAME physics)
set_target_properties(brownout_render PROPERTIES EXPORT_NAME render)
foreach(component physics render)
  install(TARGETS brownout_${component} EXPORT brownout-${component}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ${component})
  install(EXPORT brownout-${component}-targets NAMESPACE brownout:: DESTINATION ${brownout_cmake_dir}
    COMPONENT ${component})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${component}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brownout/${component}
    COMPONENT ${component} FILES_MATCHING PATTERN "*.h")
endforeach()
# The error types the renderer's headers name (the physics reports with
# std::invalid_argument).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brownout/common
  COMPONENT render FILES_MATCHING PATTERN "*.h")

# The program and the data it and the library read.
install(TARGETS brownout RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT program)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/assets ${PROJECT_SOURCE_DIR}/scenes
  DESTINATION ${brownout_data_dir} COMPONENT data)

# find_package(brownout): the config file picks the components' targets;
# a 0.x release is compatible only within its minor version (capi/).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(brownout_compatibility SameMinorVersion)
else()
  set(brownout_compatibility SameMajorVersion)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/brownoutConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/brownoutConfig.cmake INSTALL_DESTINATION ${brownout_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/brownoutConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${brownout_compatibility})
install(FILES ${PROJECT_BINARY_DIR}/package/brownoutConfig.cmake ${PROJECT_BINARY_DIR}/package/brownoutConfigVersion.cmake
  DESTINATION ${brownout_cmake_dir} COMPONENT c)

# brownout.pc (the C API), relocatable: its prefix is found from where the
# file lies, so it is right under whatever prefix the install was given.
set(brownout_pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
file(RELATIVE_PATH brownout_pc_to_prefix "/${brownout_pc_dir}" "/")
string(REGEX REPLACE "/$" "" brownout_pc_to_prefix "${brownout_pc_to_prefix}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/brownout.pc.in ${PROJECT_BINARY_DIR}/package/brownout.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/brownout.pc DESTINATION ${brownout_pc_dir} COMPONENT c)
