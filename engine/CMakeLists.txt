# The engine core: the GPU layer and the render graph, all a drawing module
# needs (the clouds module depends on this and nothing else of the engine).
add_library(engine_core STATIC
  gpu/barriers.cpp
  gpu/buffer.cpp
  gpu/buffer_view.cpp
  gpu/context.cpp
  gpu/context_owned.cpp
  gpu/descriptor_arena.cpp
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
  gpu/vulkan_functions.cpp
  graph/access.cpp
  graph/graph_compiler.cpp
  graph/graph_dot.cpp
  graph/graph_executor.cpp
  graph/render_graph.cpp
  graph/run_now.cpp
  graph/transient_pool.cpp
)
# shaders/shared/ holds the headers C++ and GLSL both include (interop.h, the engine's layouts).
set(VKCLOUDS_ENGINE_SHADERS ${CMAKE_CURRENT_SOURCE_DIR}/shaders CACHE INTERNAL "the engine's shader folder")
vkclouds_embed_shaders(engine_core FUNCTION engine::coreShader SOURCES shaders/fullscreen.vert.glsl
                       INCLUDES ${VKCLOUDS_ENGINE_SHADERS})
target_include_directories(engine_core PUBLIC ${PROJECT_SOURCE_DIR} ${VKCLOUDS_ENGINE_SHADERS})
target_link_libraries(engine_core PUBLIC Vulkan::Vulkan glm::glm)
target_compile_definitions(engine_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
vkclouds_warnings(engine_core)

if(NOT VKCLOUDS_BUILD_SAMPLES)
  return()
endif()

# The rest of the engine: scene loading, platform targets and the generic
# passes (sky, terrain, tonemap). It knows nothing of clouds.
add_library(engine STATIC
  passes/frame_uniforms.cpp
  passes/readback_pass.cpp
  passes/sky_background.cpp
  passes/terrain_pass.cpp
  passes/tonemap_pass.cpp
  platform/executable_path.cpp
  platform/fly_camera.cpp
  platform/frame_recorder.cpp
  platform/headless_target.cpp
  platform/file_input.cpp
  platform/file_output.cpp
  platform/png.cpp
  platform/progress_line.cpp
  platform/swapchain.cpp
  platform/window.cpp
  platform/window_target.cpp
  scene/camera.cpp
  scene/environment.cpp
  scene/gltf_accessors.cpp
  scene/frustum.cpp
  scene/gltf_file.cpp
  scene/gltf_loader.cpp
  scene/gltf_lod.cpp
  scene/gltf_materials.cpp
  scene/gpu_mesh.cpp
  scene/json_object.cpp
  scene/mesh.cpp
  scene/npy.cpp
  scene/npy_header.cpp
  scene/scene_file.cpp
)
vkclouds_embed_shaders(engine FUNCTION engine::engineShader INCLUDES ${VKCLOUDS_ENGINE_SHADERS} SOURCES
  shaders/sky.frag.glsl shaders/sky.vert.glsl shaders/terrain.vert.glsl shaders/terrain.frag.glsl shaders/tonemap.frag.glsl)
target_link_libraries(engine PUBLIC engine_core nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF
                             PRIVATE glfw PkgConfig::STB)
vkclouds_warnings(engine)

# Dear ImGui in a window: what a window's tool panel draws with. Only windowed programs link it.
add_library(engine_ui STATIC ui/imgui_layer.cpp)
target_link_libraries(engine_ui PUBLIC engine PRIVATE PkgConfig::IMGUI glfw)
vkclouds_warnings(engine_ui)

# The programs' shared command-line checks (header only).
add_library(engine_cli INTERFACE)
target_include_directories(engine_cli INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_cli INTERFACE CLI11::CLI11)
