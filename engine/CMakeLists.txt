# The engine: GPU layer, render graph, scene loading, platform targets and
# the generic passes (sky, terrain, tonemap). It knows nothing of clouds.
add_library(engine STATIC
  gpu/buffer.cpp
  gpu/context.cpp
  gpu/descriptors.cpp
  gpu/device.cpp
  gpu/device_selection.cpp
  gpu/gpu_timer.cpp
  gpu/graphics_pipeline.cpp
  gpu/image.cpp
  gpu/instance.cpp
  gpu/memory.cpp
  gpu/pipeline.cpp
  gpu/sampler.cpp
  gpu/spirv_reflection.cpp
  gpu/transfer.cpp
  gpu/validation_log.cpp
  gpu/vk_check.cpp
  graph/access.cpp
  graph/graph_compiler.cpp
  graph/graph_dot.cpp
  graph/graph_executor.cpp
  graph/render_graph.cpp
  graph/transient_pool.cpp
)
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(engine PUBLIC Vulkan::Vulkan glm::glm)
target_compile_definitions(engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
vkclouds_warnings(engine)
