# The clouds module: simulation, lighting and rendering of dynamic clouds.
# It depends on the engine's public headers only.
add_library(clouds STATIC
  cloud_description.cpp
  light/cloud_light.cpp
  light/light_gpu.cpp
  light/light_volume.cpp
  light/scattering.cpp
  render/cloud_instance.cpp
  render/cloud_march_pass.cpp
  render/cloud_quality.cpp
  render/cloud_upsample.cpp
  render/raymarch_cpu.cpp
  render/clouds_renderer.cpp
  render/static_density.cpp
  sim/bit_packing.cpp
  sim/ca_config.cpp
  sim/ca_cpu.cpp
  sim/ca_gpu.cpp
  sim/ca_inputs.cpp
  sim/ca_state_buffers.cpp
  sim/ca_io.cpp
  sim/ca_state.cpp
  sim/cloud_simulation.cpp
  sim/content_bounds.cpp
  sim/density.cpp
  sim/density_gpu.cpp
  sim/density_support.cpp
  sim/grid.cpp
  sim/probability_field.cpp
)
vkclouds_embed_shaders(clouds FUNCTION clouds::cloudShader SOURCES
  ${PROJECT_SOURCE_DIR}/shaders/clouds/ca_step.comp.glsl
  ${PROJECT_SOURCE_DIR}/shaders/clouds/density_smooth.comp.glsl
  ${PROJECT_SOURCE_DIR}/shaders/clouds/density_blend.comp.glsl
  ${PROJECT_SOURCE_DIR}/shaders/clouds/light_sweep.comp.glsl
  ${PROJECT_SOURCE_DIR}/shaders/clouds/cloud_march.frag.glsl
  ${PROJECT_SOURCE_DIR}/shaders/clouds/cloud_composite.frag.glsl
  ${PROJECT_SOURCE_DIR}/shaders/clouds/density_support.comp.glsl
)
target_link_libraries(clouds PUBLIC engine)
vkclouds_warnings(clouds)
