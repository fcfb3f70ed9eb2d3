# The tools: the demo terrain's generator, the CA headless (cloudsim) and the benchmarks (cloud_bench).
# cloudsim and cloud_bench drive the module's kernels directly (its internals), as tools over it do.
add_executable(terrain_gen terrain_gen/terrain_gen.cpp terrain_gen/terrain_chunks.cpp)
target_link_libraries(terrain_gen PRIVATE engine engine_cli glm::glm)
target_include_directories(terrain_gen PRIVATE ${PROJECT_SOURCE_DIR})
vkclouds_warnings(terrain_gen)

# The demo terrain is generated at build time, next to the executables.
set(VKCLOUDS_TERRAIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/terrain.glb)
add_custom_command(OUTPUT ${VKCLOUDS_TERRAIN}
  COMMAND terrain_gen --out ${VKCLOUDS_TERRAIN}
  DEPENDS terrain_gen
  COMMENT "Generating the demo terrain")
add_custom_target(terrain_asset ALL DEPENDS ${VKCLOUDS_TERRAIN})

# cloudsim: the CA headless.
add_executable(cloudsim cloudsim/main.cpp cloudsim/backends.cpp cloudsim/projection.cpp)
target_link_libraries(cloudsim PRIVATE clouds_io engine_cli)
vkclouds_warnings(cloudsim)

# cloud_bench: timings with same-run baselines.
add_executable(cloud_bench cloud_bench/main.cpp cloud_bench/code_traffic.cpp cloud_bench/comparison.cpp cloud_bench/density_bench.cpp
  cloud_bench/field_bench.cpp cloud_bench/frame_bench.cpp cloud_bench/frame_statistics.cpp cloud_bench/gpu_timing.cpp cloud_bench/light_bench.cpp
  cloud_bench/sim_bench.cpp cloud_bench/frame_comparison.cpp)
target_compile_definitions(cloud_bench PRIVATE VKCLOUDS_SCENES_DIR="${PROJECT_SOURCE_DIR}/samples/scenes")
vkclouds_embed_shaders(cloud_bench FUNCTION bench::benchShader
  SOURCES cloud_bench/shaders/copy_baseline.comp.glsl cloud_bench/shaders/ca_naive.comp.glsl
  INCLUDES ${VKCLOUDS_CLOUD_SHADERS} ${VKCLOUDS_ENGINE_SHADERS})
target_link_libraries(cloud_bench PRIVATE clouds_io vkclouds_impl sky_scene_lib engine_cli)
add_dependencies(cloud_bench terrain_asset)
vkclouds_warnings(cloud_bench)
