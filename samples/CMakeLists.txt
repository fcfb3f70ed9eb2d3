add_executable(terrain_gen tools/terrain_gen.cpp tools/terrain_chunks.cpp)
target_link_libraries(terrain_gen PRIVATE TinyGLTF::TinyGLTF CLI11::CLI11 glm::glm)
target_include_directories(terrain_gen PRIVATE ${PROJECT_SOURCE_DIR})
vkclouds_warnings(terrain_gen)

# The demo terrain is generated at build time, next to the executables.
set(VKCLOUDS_TERRAIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/terrain.glb)
add_custom_command(OUTPUT ${VKCLOUDS_TERRAIN}
  COMMAND terrain_gen --out ${VKCLOUDS_TERRAIN}
  DEPENDS terrain_gen
  COMMENT "Generating the demo terrain")
add_custom_target(terrain_asset ALL DEPENDS ${VKCLOUDS_TERRAIN})

# The sky scene, as a library (the image tests render it too) and the executable.
add_library(sky_scene_lib STATIC sky_scene/clouds_adapter.cpp sky_scene/sky_app.cpp sky_scene/sky_options.cpp
                              sky_scene/sky_renderer.cpp)
# The clouds through their public API only (vkclouds::clouds, and the JSON helper for scene files).
target_link_libraries(sky_scene_lib PUBLIC engine vkclouds::clouds vkclouds::clouds_json PRIVATE CLI11::CLI11 glfw)
vkclouds_warnings(sky_scene_lib)
add_executable(sky_scene sky_scene/main.cpp)
target_link_libraries(sky_scene PRIVATE sky_scene_lib)
vkclouds_warnings(sky_scene)
add_dependencies(sky_scene terrain_asset)

# cloudsim: the CA headless.
add_executable(cloudsim cloudsim/main.cpp cloudsim/backends.cpp cloudsim/projection.cpp)
target_link_libraries(cloudsim PRIVATE clouds_io CLI11::CLI11)
vkclouds_warnings(cloudsim)

# cloud_bench: timings with same-run baselines.
add_executable(cloud_bench cloud_bench/main.cpp cloud_bench/code_traffic.cpp cloud_bench/comparison.cpp cloud_bench/density_bench.cpp
  cloud_bench/frame_bench.cpp cloud_bench/gpu_timing.cpp cloud_bench/sim_bench.cpp)
vkclouds_embed_shaders(cloud_bench FUNCTION bench::benchShader SOURCES
  ${PROJECT_SOURCE_DIR}/shaders/bench/copy_baseline.comp.glsl
  ${PROJECT_SOURCE_DIR}/shaders/bench/ca_naive.comp.glsl)
target_link_libraries(cloud_bench PRIVATE clouds_io vkclouds_impl sky_scene_lib CLI11::CLI11)
add_dependencies(cloud_bench terrain_asset)
vkclouds_warnings(cloud_bench)
add_subdirectory(host_engine)
