# Tests mirror the source tree: physics/, render/, tools/. All run through ctest.
include(GoogleTest)
# yaml-cpp only for the tests: the goldens' JSON sidecars, and the YAML reader
# checked against it (tests/tools/yaml_document_test.cpp).
find_package(yaml-cpp REQUIRED)

add_library(brownout_test_support INTERFACE)
target_include_directories(brownout_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(brownout_test_support INTERFACE
  BROWNOUT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BROWNOUT_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  BROWNOUT_PROGRAM="$<TARGET_FILE:brownout>")

function(brownout_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE brownout_io brownout_test_support GTest::gtest_main)
  # Each binary is one ctest test per gtest case; llvmpipe gets both cores.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
endfunction()

brownout_test(physics_tests
  physics/attitude_test.cpp
  physics/biot_savart_test.cpp
  physics/dust_test.cpp
  physics/ground_cover_map_test.cpp
  physics/free_wake_test.cpp
  physics/obscuration_test.cpp
  physics/outwash_test.cpp
  physics/parallel_test.cpp
  physics/physics_step_test.cpp
  physics/trajectory_test.cpp
  physics/vortex_tree_test.cpp
  physics/wall_jet_test.cpp)
brownout_test(render_tests
  render/camera_test.cpp
  render/cluster_lighting_test.cpp
  render/dust_colour_test.cpp
  render/dust_detail_test.cpp
  render/dust_pass_test.cpp
  render/image_compare_test.cpp
  render/multiresolution_dust_test.cpp
  render/multisample_test.cpp
  render/rotor_blur_test.cpp
  render/rotor_disc_test.cpp
  render/cockpit_frame_test.cpp
  render/ground_objects_test.cpp
  render/aircraft_shadow_test.cpp
  render/terrain_sun_shadow_test.cpp
  render/terrain_texture_test.cpp
  render/airframe_test.cpp
  render/dither_test.cpp
  render/highlight_shoulder_test.cpp
  render/pad_marking_test.cpp
  render/shader_program_test.cpp
  render/triangle_mesh_test.cpp)
# Goldens have their own main: it takes --update-goldens.
add_executable(golden_tests golden/golden_test.cpp)
target_link_libraries(golden_tests PRIVATE brownout_io brownout_test_support GTest::gtest yaml-cpp)
gtest_discover_tests(golden_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")
brownout_test(tools_tests
  tools/briefing_overlay_test.cpp
  tools/scene_file_test.cpp
  tools/cluster_csv_test.cpp
  tools/bad_input_test.cpp
  tools/cli_test.cpp
  tools/crash_safety_test.cpp
  tools/comparison_test.cpp
  tools/physics_file_test.cpp
  tools/png_write_queue_test.cpp
  tools/sweep_test.cpp
  tools/write_failure_test.cpp
  tools/yaml_document_test.cpp)
target_link_libraries(tools_tests PRIVATE yaml-cpp)
add_dependencies(tools_tests brownout)

# The C API through libbrownout itself: error paths, and what it hands out
# against the C++ core.
brownout_test(capi_tests capi/capi_test.cpp)
target_link_libraries(capi_tests PRIVATE brownout_c)

# The physics' bits whichever libm variants glibc picks for the CPU
# (tests/determinism/libm_variants_test.cmake).
add_test(NAME determinism.libm_variants COMMAND ${CMAKE_COMMAND}
  -DBROWNOUT=$<TARGET_FILE:brownout> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/golden/mixed_zone_chase.yaml
  -DWORK_DIR=${PROJECT_BINARY_DIR}/libm-variants
  -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism/libm_variants_test.cmake)
set_tests_properties(determinism.libm_variants PROPERTIES TIMEOUT 300)

# The install: into a folder of the build tree, then only what was
# installed (tests/install/install_test.cmake). Needs the whole build.
add_test(NAME install.package COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test -DVERSION=${PROJECT_VERSION}
  -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DSANITIZE=${BROWNOUT_SANITIZE}
  -DBINDIR=${CMAKE_INSTALL_BINDIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
  -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.package PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2")
