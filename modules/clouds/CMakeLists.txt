# The clouds module: simulation, lighting and rendering of dynamic clouds.
#
#   clouds                 the module's own code; depends on the engine core (GPU layer, render graph) only
#   vkclouds_impl          the public API's implementation (static, for the shared library and white-box tests)
#   vkclouds::clouds       the public API as a shared library (include/vkclouds/): what hosts and samples link;
#                          it exports the API alone and needs only the Vulkan headers and loader
#   vkclouds::clouds_json  optional: cloud descriptions and quality from JSON (with the samples; not installed)
#   clouds_io              the readers behind it and the tools' .npy files (uses the engine's scene helpers)
add_library(clouds STATIC
  light/cloud_light.cpp
  light/cloud_light_stages.cpp
  light/light_gpu.cpp
  light/owned_light_target.cpp
  light/light_orders.cpp
  light/light_visibility.cpp
  light/light_volume.cpp
  light/scattering.cpp
  render/cloud_cluster_march.cpp
  render/cloud_clusters.cpp
  render/cloud_instance.cpp
  render/cloud_march_pass.cpp
  render/cloud_quality.cpp
  render/cloud_render_scale.cpp
  render/cloud_schedule.cpp
  render/cloud_occluders.cpp
  render/cloud_orientation.cpp
  render/cloud_shadow_map.cpp
  render/cloud_temporal.cpp
  render/cloud_upsample.cpp
  render/cloud_view.cpp
  render/raymarch_cpu.cpp
  render/clouds_renderer.cpp
  render/static_density.cpp
  render/tiny_cloud_atlas.cpp
  render/tiny_cloud_march.cpp
  sim/bit_packing.cpp
  sim/ca_config.cpp
  sim/ca_cpu.cpp
  sim/ca_gpu.cpp
  sim/ca_inputs.cpp
  sim/ca_state_buffers.cpp
  sim/ca_state.cpp
  sim/cloud_simulation.cpp
  sim/cloud_simulation_readback.cpp
  sim/simulation_footprint.cpp
  sim/content_bounds.cpp
  sim/density.cpp
  sim/density_gpu.cpp
  sim/density_support.cpp
  sim/grid.cpp
  sim/probability_field.cpp
)
# Every shaders/*.{comp,frag,vert}.glsl is a pass's shader, embedded and found by cloudShader("name.stage"):
# a new pass is one shader file and one call. Other .glsl files there are included pieces.
file(GLOB cloud_shaders CONFIGURE_DEPENDS shaders/*.comp.glsl shaders/*.frag.glsl shaders/*.vert.glsl)
set(VKCLOUDS_CLOUD_SHADERS ${CMAKE_CURRENT_SOURCE_DIR}/shaders CACHE INTERNAL "the clouds module's shader folder")
vkclouds_embed_shaders(clouds FUNCTION clouds::cloudShader SOURCES ${cloud_shaders}
                       INCLUDES ${VKCLOUDS_CLOUD_SHADERS} ${VKCLOUDS_ENGINE_SHADERS})
target_include_directories(clouds PUBLIC ${VKCLOUDS_CLOUD_SHADERS})
target_link_libraries(clouds PUBLIC engine_core)
vkclouds_warnings(clouds)

add_library(vkclouds_impl STATIC
  api/api_errors.cpp
  api/context_impl.cpp
  api/conversion.cpp
  api/device_requirements.cpp
  api/frame_work.cpp
  api/host_targets.cpp
  api/shadows.cpp
  api/tiny_clouds.cpp
)
target_include_directories(vkclouds_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vkclouds_impl PUBLIC clouds)
vkclouds_warnings(vkclouds_impl)

add_library(vkclouds SHARED api/cloud_field.cpp api/context.cpp api/public_types.cpp)
add_library(vkclouds::clouds ALIAS vkclouds)
target_include_directories(vkclouds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The internals are static archives linked in and hidden (--exclude-libs): only VKCLOUDS_API is exported.
# Every Vulkan command goes through the host's vkGetInstanceProcAddr, so the library needs no loader
# (--as-needed drops the one the engine core's interface brings; tests/consumer/check_library.sh checks).
target_link_libraries(vkclouds PUBLIC Vulkan::Headers PRIVATE vkclouds_impl "-Wl,--exclude-libs,ALL")
target_link_options(vkclouds PRIVATE -Wl,--as-needed -Wl,--no-undefined)
set_target_properties(vkclouds PROPERTIES EXPORT_NAME clouds CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                          VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
vkclouds_warnings(vkclouds)

install(TARGETS vkclouds EXPORT vkcloudsTargets)
install(DIRECTORY include/vkclouds DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN cloud_json.h EXCLUDE)
install(EXPORT vkcloudsTargets NAMESPACE vkclouds:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkclouds)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vkcloudsConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/vkcloudsConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkclouds)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vkcloudsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vkcloudsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/vkcloudsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkclouds)

if(TARGET engine)  # the samples' layers are configured
  add_library(clouds_io STATIC io/ca_io.cpp io/cloud_json.cpp)
  target_link_libraries(clouds_io PUBLIC clouds engine)
  # The public key list (vkclouds::kSimulationKeys) the reader holds descriptions to.
  target_include_directories(clouds_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  vkclouds_warnings(clouds_io)

  add_library(vkclouds_json STATIC io/cloud_json_api.cpp io/cloud_json_writer.cpp)
  add_library(vkclouds::clouds_json ALIAS vkclouds_json)
  target_link_libraries(vkclouds_json PUBLIC vkclouds PRIVATE clouds_io vkclouds_impl)
  vkclouds_warnings(vkclouds_json)
endif()
