# The renderer: OSMesa/EGL context, passes, image I/O. Reads physics
# snapshots; never changes physics state.
add_library(brownout_render
  aircraft_pass.cpp
  aircraft_shadow_map.cpp
  atomic_file.cpp
  camera.cpp
  cluster_lighting.cpp
  cluster_radiance.cpp
  dust_detail.cpp
  dust_detail_texture.cpp
  dust_pass.cpp
  display_transfer.cpp
  frame_renderer.cpp
  frame_stage_times.cpp
  ground_objects.cpp
  framebuffer.cpp
  gl_context.cpp
  gl_context_egl.cpp
  gl_context_osmesa.cpp
  gl_loader.cpp
  image_compare.cpp
  multisample_resolve.cpp
  interrupt_cleanup.cpp
  png_writer.cpp
  rotor_blur.cpp
  resolve_pass.cpp
  shader_program.cpp
  sky_pass.cpp
  sun_shadow_texture.cpp
  terrain_sun_shadow.cpp
  triangle_mesh.cpp
  terrain_pass.cpp
  text_renderer.cpp
  video_writer.cpp
)
target_include_directories(brownout_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/brownout>)
target_link_libraries(brownout_render
  PUBLIC brownout_physics Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::STB PkgConfig::SPNG assimp::assimp)
