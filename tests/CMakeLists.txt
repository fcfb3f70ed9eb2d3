find_package(GTest REQUIRED)
include(GoogleTest)

# vkclouds_test(<name> SOURCES ... LIBS ...): one GoogleTest binary, its
# tests registered with ctest individually.
function(vkclouds_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(NOT "test_support" IN_LIST ARG_LIBS)
    target_compile_definitions(${name} PRIVATE VKCLOUDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               VKCLOUDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  endif()
  vkclouds_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Tier 1: logic without a GPU.
vkclouds_test(graph_tests
  SOURCES graph/render_graph_test.cpp graph/graph_barrier_test.cpp graph/graph_misuse_test.cpp
          graph/device_selection_test.cpp
  LIBS engine LABELS cpu)

# Shaders used only by the tests.
add_library(test_support STATIC support/empty.cpp)
vkclouds_embed_shaders(test_support FUNCTION tests::testShader SOURCES
  shaders/fill_squares.comp.glsl shaders/sum_rows.comp.glsl shaders/sum_texels.comp.glsl shaders/write_image.comp.glsl
  shaders/sample_image.frag.glsl INCLUDES ${VKCLOUDS_ENGINE_SHADERS})
target_link_libraries(test_support PUBLIC engine)
target_include_directories(test_support PUBLIC ${PROJECT_SOURCE_DIR})

# Tier 2: GPU work on lavapipe, validation on.
vkclouds_test(gpu_tests
  SOURCES gpu/context_test.cpp gpu/compute_test.cpp gpu/gpu_timer_test.cpp gpu/graph_execution_test.cpp
  LIBS test_support LABELS gpu)

# Scene loading: glTF and scene files (CPU only; the terrain asset must exist).
vkclouds_test(scene_tests SOURCES scene/file_input_test.cpp scene/file_output_test.cpp scene/gltf_invalid_test.cpp scene/frustum_test.cpp scene/gltf_loader_test.cpp scene/gltf_hierarchy_test.cpp scene/npy_test.cpp
  scene/scene_file_test.cpp scene/progress_line_test.cpp LIBS engine LABELS cpu)
target_link_libraries(scene_tests PRIVATE PkgConfig::STB)
add_dependencies(scene_tests terrain_asset)
# The clouds' JSON readers and writers (CPU only).
vkclouds_test(json_tests SOURCES api/cloud_json_round_trip_test.cpp LIBS engine vkclouds::clouds_json LABELS cpu)
# sky_scene's scene files, saved and loaded (CPU only).
vkclouds_test(samples_tests SOURCES samples/scene_saver_test.cpp samples/pass_history_test.cpp LIBS sky_scene_lib LABELS cpu)
target_include_directories(samples_tests PRIVATE ${PROJECT_SOURCE_DIR})
vkclouds_test(tools_tests SOURCES tools/terrain_chunks_test.cpp ${PROJECT_SOURCE_DIR}/tools/terrain_gen/terrain_chunks.cpp
  tools/frame_statistics_test.cpp ${PROJECT_SOURCE_DIR}/tools/cloud_bench/frame_statistics.cpp LABELS cpu)
target_include_directories(tools_tests PRIVATE ${PROJECT_SOURCE_DIR})

# Tier 3: images against goldens.
target_sources(test_support PRIVATE support/golden_image.cpp)
target_compile_definitions(test_support PUBLIC VKCLOUDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               VKCLOUDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
vkclouds_test(image_tests SOURCES image/sky_image_test.cpp image/host_engine_test.cpp image/scene_editor_test.cpp
  image/temporal_image_test.cpp LIBS test_support sky_scene_lib LABELS image)
add_dependencies(image_tests host_engine)
add_dependencies(image_tests terrain_asset)

# Re-renders every golden image (look at tests/golden/*.png before committing).
add_custom_target(bless-goldens
  COMMAND ${CMAKE_COMMAND} -E env VKCLOUDS_BLESS_GOLDENS=1 ${CMAKE_CTEST_COMMAND} -L image --output-on-failure
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  DEPENDS image_tests
  COMMENT "Blessing golden images into tests/golden/")

# The window path, on a virtual display (skipped with a message without xvfb-run).
add_executable(window_tests window/window_test.cpp window/panel_test.cpp)
target_link_libraries(window_tests PRIVATE sky_scene_window PkgConfig::IMGUI glfw GTest::gtest GTest::gtest_main)
target_compile_definitions(window_tests PRIVATE VKCLOUDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
vkclouds_warnings(window_tests)
add_dependencies(window_tests terrain_asset)
set(XVFB ${CMAKE_CURRENT_SOURCE_DIR}/window/run_under_xvfb.sh)
add_test(NAME window.target COMMAND ${XVFB} $<TARGET_FILE:window_tests> --gtest_filter=WindowTarget.*)
add_test(NAME window.panel COMMAND ${XVFB} $<TARGET_FILE:window_tests> --gtest_filter=PanelTest.*)
add_test(NAME window.sky_scene_no_panel COMMAND ${XVFB} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 0 "validation: 0 error\\(s\\), 0 warning\\(s\\)"
         $<TARGET_FILE:sky_scene> --frames 3 --validation --no-panel --width 320 --height 200)
add_test(NAME window.sky_scene COMMAND ${XVFB} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 0 "validation: 0 error\\(s\\), 0 warning\\(s\\)"
         $<TARGET_FILE:sky_scene> --frames 5 --validation --width 320 --height 200)
add_test(NAME window.cloud_field COMMAND ${XVFB} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 0 "validation: 0 error\\(s\\), 0 warning\\(s\\)"
         $<TARGET_FILE:sky_scene> --frames 3 --validation --width 320 --height 180
         --scene ${PROJECT_SOURCE_DIR}/samples/scenes/cumulus_field.json)
set_tests_properties(window.target window.panel window.sky_scene window.sky_scene_no_panel window.cloud_field PROPERTIES SKIP_RETURN_CODE 77 LABELS window RESOURCE_LOCK xvfb)

# The sample's command line: bad input exits with code 2 and says why.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(vkclouds_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${code} ${pattern} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
set(SKY $<TARGET_FILE:sky_scene>)
# What the CLI tests write (made here: a fresh build has no such folder yet).
set(OUT ${PROJECT_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${OUT})
vkclouds_cli_test(help 0 "--headless" ${SKY} --help)
vkclouds_cli_test(bad_number 2 "--width" ${SKY} --headless --width abc)
vkclouds_cli_test(out_of_range 2 "--width" ${SKY} --headless --width 5)
# Every float flag is checked for a finite number (CLI11's ranges let "nan" through), every file flag for a regular
# file (a FIFO would block the open).
vkclouds_cli_test(empty_display 0 "no display found" env DISPLAY= WAYLAND_DISPLAY= ${SKY} --width 32 --height 32
                  --out ${OUT}/empty_display.png)
vkclouds_cli_test(nan_flag 2 "--exposure.*'nan' is not a finite number" ${SKY} --headless --exposure nan)
vkclouds_cli_test(inf_flag 2 "--sun-elevation.*'inf' is not a finite number" ${SKY} --headless --sun-elevation inf)
vkclouds_cli_test(huge_flag 2 "--fov.*'1e400' is not a finite number" ${SKY} --headless --fov 1e400)
execute_process(COMMAND mkfifo ${OUT}/fifo.json ERROR_QUIET)  # made again by each configure
vkclouds_cli_test(fifo_scene 2 "fifo.json' is not a regular file" timeout 20 ${SKY} --headless
                  --scene ${OUT}/fifo.json)
vkclouds_cli_test(directory_gltf 2 "is not a regular file" ${SKY} --headless --gltf ${DATA})
# Output paths are checked before the work: a missing folder, a file in the way, a folder as the file.
vkclouds_cli_test(out_missing_folder 2 "--out '/nonexistent-vkclouds/sky.png': the folder '/nonexistent-vkclouds' does not exist"
                  ${SKY} --headless --out /nonexistent-vkclouds/sky.png)
# A full disk (/dev/full, a device: written to, never replaced by the temporary file) and a folder the user may not
# write in (root is dropped to nobody for it: root writes anywhere).
vkclouds_cli_test(out_disk_full 2 "cannot write '/dev/full': writing it failed \\(No space left on device\\)"
                  ${SKY} --headless --no-clouds --width 32 --height 32 --out /dev/full)
add_test(NAME cli.out_read_only_folder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_read_only_folder.sh ${EXPECT} ${SKY})
set_tests_properties(cli.out_read_only_folder PROPERTIES LABELS cli)
vkclouds_cli_test(truncated_density 2 "density_truncated.npy': its shape needs 32 bytes of data but the file has 22"
                  ${SKY} --headless --width 32 --height 32 --density ${DATA}/density_truncated.npy)
vkclouds_cli_test(time_lapse_is_a_file 2 "--time-lapse '.*invalid.json': is a file, not a folder"
                  ${SKY} --headless --no-clouds --width 32 --height 32 --time-lapse ${DATA}/invalid.json)
vkclouds_cli_test(out_under_a_file 2 "is not a folder" ${SKY} --headless --out ${DATA}/invalid.json/sky.png)
vkclouds_cli_test(out_raw_is_a_folder 2 "--out-raw.*is a folder, not a file" ${SKY} --headless --out-raw ${OUT})
vkclouds_cli_test(frame_times_is_a_folder 2 "--frame-times.*is a folder, not a file" ${SKY} --headless --no-clouds
                  --width 32 --height 32 --frame-times ${OUT})
vkclouds_cli_test(terrain_gen_out_missing 2 "--out '/nonexistent-vkclouds/t.glb'" $<TARGET_FILE:terrain_gen>
                  --out /nonexistent-vkclouds/t.glb)
vkclouds_cli_test(cloud_bench_json_missing 2 "--json '/nonexistent-vkclouds/b.json'" $<TARGET_FILE:cloud_bench>
                  --json /nonexistent-vkclouds/b.json)
vkclouds_cli_test(terrain_gen_too_many_chunks 2 "--grid 2049 with --chunk 1 makes 4194304 chunks, at most 16384"
                  timeout 20 $<TARGET_FILE:terrain_gen> --grid 2049 --chunk 1 --out ${OUT}/chunks.glb)
vkclouds_cli_test(terrain_gen_nan 2 "--relief.*'nan' is not a finite number" $<TARGET_FILE:terrain_gen> --relief nan
                  --out ${OUT}/never.glb)
# Hostile inputs, by class (docs/testing.md, "Robustness"): every input a program reads is a regular file read whole
# (a FIFO named inside a file, or by a glTF's external buffer, never blocks; a folder is no bad_alloc), a path the
# system cannot examine is an input error, outputs never overwrite each other or an input, an empty value is no default.
string(REPEAT "a" 300 LONG_NAME)
file(WRITE ${OUT}/terrain_name_too_long.json "{\"terrain\": \"/tmp/${LONG_NAME}\"}")
vkclouds_cli_test(terrain_name_too_long 2 "cannot be examined \\(File name too long\\)" ${SKY} --headless
                  --scene ${OUT}/terrain_name_too_long.json)
file(WRITE ${OUT}/density_fifo.json "{\"density_file\": \"${OUT}/fifo.json\"}")
vkclouds_cli_test(density_file_fifo 2 "fifo.json': is not a regular file" timeout 20 $<TARGET_FILE:cloudsim> --steps 1
                  --cloud ${OUT}/density_fifo.json)
file(WRITE ${OUT}/buffer_fifo.gltf "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \"fifo.json\", \"byteLength\": 4}]}")
vkclouds_cli_test(gltf_buffer_fifo 2 "external file '.*fifo.json': is not a regular file" timeout 20 ${SKY} --headless
                  --no-clouds --width 32 --height 32 --gltf ${OUT}/buffer_fifo.gltf)
file(WRITE ${OUT}/buffer_folder.gltf "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \".\", \"byteLength\": 4}]}")
vkclouds_cli_test(gltf_buffer_folder 2 "is a folder, not a file" timeout 20 ${SKY} --headless --no-clouds --width 32
                  --height 32 --gltf ${OUT}/buffer_folder.gltf)
vkclouds_cli_test(bench_field_scene_fifo 2 "--field-scene '.*fifo.json': is not a regular file" timeout 20
                  $<TARGET_FILE:cloud_bench> --field --field-counts 1 --frames 1 --field-scene ${OUT}/fifo.json)
vkclouds_cli_test(scene_nul_byte 2 "a NUL byte at offset 23" ${SKY} --headless --scene ${DATA}/scene_nul_byte.json)
string(REPEAT "{}," 4096 MANY_CLOUDS)
file(WRITE ${OUT}/too_many_clouds.json "{\"clouds\": [${MANY_CLOUDS}{}]}")
vkclouds_cli_test(too_many_clouds 2 "lists 4097 clouds.*at most 4096" ${SKY} --headless --scene ${OUT}/too_many_clouds.json)
vkclouds_cli_test(field_fractional_grid 2 "grid: expected whole numbers" ${SKY} --headless
                  --scene ${DATA}/field_fractional_grid.json)
vkclouds_cli_test(outputs_clash 2 "--out and --out-raw both name" ${SKY} --headless --out ${OUT}/clash.png
                  --out-raw ${OUT}/clash.png)
vkclouds_cli_test(cloudsim_outputs_clash 2 "--dump and --dump-density both name" $<TARGET_FILE:cloudsim> --size 8,8,8
                  --steps 1 --dump ${OUT}/clash.npy --dump-density ${OUT}/clash.npy)
vkclouds_cli_test(empty_value 2 "--temporal: an empty value" ${SKY} --headless --temporal=)
vkclouds_cli_test(cloudsim_empty_value 2 "--seed: an empty value" $<TARGET_FILE:cloudsim> --seed=)
vkclouds_cli_test(no_clouds_and_density 2 "--no-clouds draws no cloud: --density would be ignored" ${SKY} --headless
                  --no-clouds --density ${DATA}/density_2x2x2.npy)
vkclouds_cli_test(warm_up_and_density 2 "--warm-up with --density" ${SKY} --headless --warm-up 5 --density ${DATA}/density_2x2x2.npy)
vkclouds_cli_test(cloudsim_snapshots_nowhere 2 "--snapshots needs --snapshot-png" $<TARGET_FILE:cloudsim> --size 8,8,8
                  --steps 5 --snapshots 0,5)
vkclouds_cli_test(terrain_gen_empty_level 2 "--lod-levels 6 needs --chunk a multiple of 32, got 3"
                  $<TARGET_FILE:terrain_gen> --grid 33 --chunk 3 --lod-levels 6 --out ${OUT}/never.glb)
vkclouds_cli_test(unknown_flag 2 "--colour" ${SKY} --headless --colour red)
vkclouds_cli_test(missing_gltf 2 "nowhere.glb" ${SKY} --headless --gltf /nowhere.glb)
vkclouds_cli_test(bad_gltf 2 "not_gltf.gltf" ${SKY} --headless --gltf ${DATA}/not_gltf.gltf)
vkclouds_cli_test(invalid_scene_json 2 "invalid JSON" ${SKY} --headless --scene ${DATA}/invalid.json)
# Numbers a double cannot hold and documents nested deeper than the parser allows are input errors, not crashes.
file(WRITE ${OUT}/huge_number.json "{\"camera\": {\"fov\": 1e400}}")
vkclouds_cli_test(huge_number_json 2 "huge_number.json.*number overflow" ${SKY} --headless --scene ${OUT}/huge_number.json)
string(REPEAT "[" 100000 deepOpen)
file(WRITE ${OUT}/deep.json "{\"clouds\": ${deepOpen}")
vkclouds_cli_test(deep_json 2 "deep.json.*nested deeper than 64 levels" ${SKY} --headless --scene ${OUT}/deep.json)
vkclouds_cli_test(scene_out_of_range 2 "camera.fov: 400 is out of range" ${SKY} --headless --scene ${DATA}/bad_fov.json)
vkclouds_cli_test(camera_position 2 "camera-position" ${SKY} --headless --camera-position 1,2)
vkclouds_cli_test(unknown_device 1 "no Vulkan device name contains 'no-such-gpu'" ${SKY} --headless --device no-such-gpu)
vkclouds_cli_test(headless_png 0 "validation: 0 error" ${SKY} --headless --validation --width 64 --height 40
                  --out ${OUT}/cli_sky.png)
add_test(NAME cli.no_vulkan_driver COMMAND ${CMAKE_COMMAND} -E env VK_DRIVER_FILES=/nonexistent/icd.json
         VK_ICD_FILENAMES=/nonexistent/icd.json ${EXPECT} 1 "no Vulkan (driver|device) found" ${SKY} --headless)
set_tests_properties(cli.no_vulkan_driver PROPERTIES LABELS cli)
# A driver manifest that is not JSON: the loader answers VK_ERROR_OUT_OF_HOST_MEMORY, the message says what it means.
add_test(NAME cli.broken_vulkan_driver COMMAND ${CMAKE_COMMAND} -E env VK_DRIVER_FILES=${DATA}/invalid.json
         VK_ICD_FILENAMES=${DATA}/invalid.json ${EXPECT} 1 "a driver or layer manifest is probably broken, VK_DRIVER_FILES=.*invalid.json"
         ${SKY} --headless)
set_tests_properties(cli.broken_vulkan_driver PROPERTIES LABELS cli)

# cloud_bench: a variant of the step timed against the built-in one (here the built-in one itself).
set(BENCH $<TARGET_FILE:cloud_bench>)
vkclouds_cli_test(bench_compare_step 0 "compared step: .* same states: yes" ${BENCH} --sizes 16 --no-cpu --iterations 3
                  --validation --compare-step ${PROJECT_BINARY_DIR}/modules/clouds/spirv/ca_step.comp.spv)
vkclouds_cli_test(bench_compare_density 0 "compared density smoothing: .* same density pairs: yes" ${BENCH} --sizes 16 --no-cpu
                  --iterations 3 --validation --compare-density ${PROJECT_BINARY_DIR}/modules/clouds/spirv/density_smooth.comp.spv)
vkclouds_cli_test(bench_compare_not_spirv 2 "is not SPIR-V" ${BENCH} --sizes 16 --compare-step ${DATA}/invalid.json)
vkclouds_cli_test(bench_simulation_validation 0 "validation: 0 error" ${BENCH} --sizes 16 --iterations 3 --validation)
vkclouds_cli_test(bench_field_validation 0 "validation: 0 error" ${BENCH} --field --field-counts 1,4 --frames 3 --validation)
vkclouds_cli_test(bench_field_not_square 2 "3 is not a perfect square" ${BENCH} --field --field-counts 3 --frames 2)
vkclouds_cli_test(bench_frame_validation 0 "validation: 0 error" ${BENCH} --frame --sizes 16 --frames 2 --validation)
vkclouds_cli_test(bench_frame_baseline 0 "^16\\^3 +baseline +[0-9.]+ +[0-9.]+" ${BENCH} --frame --sizes 16 --frames 2)
# The orders model's row of the model comparison, its clouds against the escape model's as the last column.
vkclouds_cli_test(bench_frame_model 0 "^16\\^3 +orders +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+x +[0-9.]+ +[0-9.]+x +[0-9.]+x$" ${BENCH} --frame
                  --sizes 16 --frames 2)

# The cloud simulation.
vkclouds_test(clouds_cpu_tests SOURCES clouds/ca_random_test.cpp clouds/ca_rules_test.cpp clouds/cloud_clusters_test.cpp clouds/cloud_occluders_test.cpp clouds/cloud_orientation_test.cpp clouds/cloud_schedule_test.cpp clouds/content_bounds_test.cpp clouds/render_scale_test.cpp
  clouds/escape_model_test.cpp clouds/lighting_test.cpp clouds/sun_step_test.cpp LIBS clouds vkclouds_impl LABELS cpu)
vkclouds_test(clouds_gpu_tests SOURCES clouds/ca_gpu_test.cpp clouds/ca_long_run_test.cpp clouds/density_test.cpp
  clouds/density_support_test.cpp clouds/simulation_footprint_test.cpp
  LIBS clouds vkclouds_impl test_support sky_scene_lib LABELS gpu)
vkclouds_test(clouds_render_tests SOURCES clouds/render_gpu_test.cpp clouds/sky_orders_test.cpp clouds/cloud_shadow_test.cpp clouds/inter_cloud_shadow_test.cpp
  clouds/light_orders_test.cpp clouds/light_stages_test.cpp clouds/light_sweep_test.cpp
  support/cloud_harness.cpp
  LIBS clouds vkclouds_impl test_support sky_scene_lib LABELS gpu)

# cloudsim's command line and dumps.
set(CLOUDSIM $<TARGET_FILE:cloudsim>)
vkclouds_cli_test(cloudsim_help 0 "--backend" ${CLOUDSIM} --help)
vkclouds_cli_test(cloudsim_zero_size 2 "--size" ${CLOUDSIM} --size 0,4,4)
vkclouds_cli_test(cloudsim_two_axes 2 "expected X,Y,Z" ${CLOUDSIM} --size 4,4)
vkclouds_cli_test(cloudsim_rule 2 "--rule" ${CLOUDSIM} --rule conway)
vkclouds_cli_test(cloudsim_t_ext 2 "--t-ext" ${CLOUDSIM} --t-ext 300)
vkclouds_cli_test(cloudsim_probability 2 "--p-hum" ${CLOUDSIM} --p-hum 2)
vkclouds_cli_test(cloudsim_cpu_too_big 2 "--backend cpu: a 1024x1024x1024 grid is beyond the CPU oracle's 134217728 voxels"
                  timeout 20 ${CLOUDSIM} --size 1024,1024,1024 --steps 1 --backend cpu)
vkclouds_cli_test(bench_beyond_device 2 "a 512x512x512 simulation needs .* \\(maxStorageBufferRange\\)"
                  timeout 20 ${BENCH} --sizes 512 --no-cpu --iterations 3)
vkclouds_cli_test(cloudsim_nan 2 "--p-act.*'nan' is not a finite number" ${CLOUDSIM} --p-act nan)
vkclouds_cli_test(cloudsim_dump_missing 2 "--dump '/nonexistent-vkclouds/s.npy'" ${CLOUDSIM} --size 8,8,8 --steps 1
                  --dump /nonexistent-vkclouds/s.npy)
vkclouds_cli_test(cloudsim_fifo 2 "is not a regular file" timeout 20 ${CLOUDSIM} --init ${OUT}/fifo.json)
vkclouds_cli_test(cloudsim_bad_init 2 "not a .npy file" ${CLOUDSIM} --init ${DATA}/invalid.json)
vkclouds_cli_test(cloudsim_cloud_key 2 "unknown key 'colour'" ${CLOUDSIM} --cloud ${DATA}/cloud_bad_key.json)
vkclouds_cli_test(cloudsim_cloud_value 2 "t_ext" ${CLOUDSIM} --cloud ${DATA}/cloud_bad_value.json)
vkclouds_cli_test(cloudsim_warm_up_is_for_scenes 0 "warm_up_steps \\(30\\) is for scenes" ${CLOUDSIM}
                  --cloud ${DATA}/cloud_warm_up.json --steps 4 --report-every 4)
vkclouds_cli_test(cloudsim_frozen_cloud 0 "\"dynamics\": false freezes the cloud in scenes. cloudsim steps it all the same"
                  ${CLOUDSIM} --cloud ${DATA}/cloud_frozen.json --steps 2)
vkclouds_cli_test(cloudsim_static_density 2 "cloud_static.json: density_file is a static density. cloudsim steps a simulation"
                  ${CLOUDSIM} --cloud ${DATA}/cloud_static.json --steps 2)
vkclouds_cli_test(cloudsim_too_many_snapshots 2 "--snapshots: 65 steps to picture, at most 64"
                  ${CLOUDSIM} --steps 64 --snapshots 0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,40,41,42,43,44,45,46,47,48,49,50,51,52,53,54,55,56,57,58,59,60,61,62,63,64 --snapshot-png ${OUT}/many.png)
vkclouds_cli_test(cloudsim_snapshot_range 2 "beyond --steps" ${CLOUDSIM} --steps 5 --snapshots 9 --snapshot-png ${OUT}/x.png)
# The same run on both backends dumps identical files; NumPy reads them.
set(CLOUD_ARGS --size 40,24,30 --seed 7 --cloud ${DATA}/cloud_small.json)
set(DUMP_ARGS ${CLOUD_ARGS} --steps 60)
vkclouds_cli_test(cloudsim_dump_gpu 0 "wrote" ${CLOUDSIM} ${DUMP_ARGS} --backend gpu --validation
                  --dump ${OUT}/gpu_state.npy --dump-density ${OUT}/gpu_density.npy)
vkclouds_cli_test(cloudsim_dump_cpu 0 "wrote" ${CLOUDSIM} ${DUMP_ARGS} --backend cpu
                  --dump ${OUT}/cpu_state.npy --dump-density ${OUT}/cpu_density.npy)
# Fixtures: running a reader alone (ctest -R) runs the dump it reads first.
set_tests_properties(cli.cloudsim_dump_gpu PROPERTIES FIXTURES_SETUP gpu_dump)
set_tests_properties(cli.cloudsim_dump_cpu PROPERTIES FIXTURES_SETUP cpu_dump)
add_test(NAME cli.cloudsim_backends_agree COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/gpu_state.npy ${OUT}/cpu_state.npy)
set_tests_properties(cli.cloudsim_backends_agree PROPERTIES FIXTURES_REQUIRED "gpu_dump;cpu_dump" LABELS cli)
# Debian's python3, which python3-numpy installs into (not a pyenv one on PATH).
find_program(SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME cli.cloudsim_numpy_reads_dumps COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_npy.py
         ${OUT}/gpu_state.npy ${OUT}/gpu_density.npy 40,24,30)
set_tests_properties(cli.cloudsim_numpy_reads_dumps PROPERTIES FIXTURES_REQUIRED gpu_dump LABELS cli)
vkclouds_cli_test(cloudsim_init_shape 2 "state shape" ${CLOUDSIM} --size 8,8,8 --init ${OUT}/cpu_state.npy)
set_tests_properties(cli.cloudsim_init_shape PROPERTIES FIXTURES_REQUIRED cpu_dump)
vkclouds_cli_test(cloudsim_resume 0 "step     10" ${CLOUDSIM} ${CLOUD_ARGS} --steps 10 --init ${OUT}/cpu_state.npy)
set_tests_properties(cli.cloudsim_resume PROPERTIES FIXTURES_REQUIRED cpu_dump)

# sky_scene's cloud flags and files.
vkclouds_cli_test(sky_quality 2 "--quality" ${SKY} --headless --quality extreme)
vkclouds_cli_test(sky_light_scale 2 "--light-scale" ${SKY} --headless --light-scale 0.3)
vkclouds_cli_test(sky_temporal 2 "--temporal" ${SKY} --headless --temporal 3)
vkclouds_cli_test(sky_render_scale 2 "--render-scale" ${SKY} --headless --render-scale 0.7)
vkclouds_cli_test(sky_warm_up 2 "--warm-up" ${SKY} --headless --warm-up -3)
vkclouds_cli_test(sky_terrain_detail 2 "--terrain-detail" ${SKY} --headless --terrain-detail 0)
# Sizes beyond the device or past the caps: refused up front (in seconds, not after minutes of CPU work), the limit named.
vkclouds_cli_test(grid_beyond_device 2 "clouds\\[0\\]: .*a 1024x1024x1024 simulation needs 769 MiB for its CA state buffer. the device's storage buffers hold at most [0-9]+ MiB \\(maxStorageBufferRange\\)"
                  timeout 20 ${SKY} --headless --cloud ${DATA}/cloud_beyond_device.json)
vkclouds_cli_test(clouds_beyond_device_memory 2 "clouds\\[[0-9]+\\]: .*a 256x256x256 simulation needs at least [0-9]+ MiB of device memory. the device has [0-9]+ MiB left"
                  timeout 60 ${SKY} --headless --scene ${DATA}/scene_beyond_device.json)
vkclouds_cli_test(shape_too_many_ellipsoids 2 "cloud_many_ellipsoids.json.shape: has 257 ellipsoids, at most 256"
                  timeout 20 ${SKY} --headless --cloud ${DATA}/cloud_many_ellipsoids.json)
vkclouds_cli_test(cloud_bad_warm_up 2 "warm_up_steps: -5 is out of range" ${SKY} --headless --cloud ${DATA}/cloud_bad_warm_up.json)
vkclouds_cli_test(sky_bad_density 2 "not a .npy file" ${SKY} --headless --density ${DATA}/invalid.json)
vkclouds_cli_test(sky_scattering_orders_range 2 "--scattering-orders" ${SKY} --headless --scattering-orders 0)
vkclouds_cli_test(sky_per_slice_spread 2 "per-slice light sweep is whole in one frame" ${SKY} --headless --light-sweep per-slice --light-frames 3)
vkclouds_cli_test(scene_bad_temporal 2 "scene_bad_temporal.json.*temporal.*must be 1 \\(off\\), 4 or 16" ${SKY} --headless --scene ${DATA}/scene_bad_temporal.json)
vkclouds_cli_test(sky_bad_cloud 2 "clouds\\[0\\].albedo: 1.5 is out of range" ${SKY} --headless --scene ${DATA}/scene_bad_cloud.json)
vkclouds_cli_test(sky_two_clouds 0 "clouds: 2" ${SKY} --headless --validation --width 64 --height 40 --frames 4
                  --frame-seconds 0.1 --scene ${DATA}/scene_clouds.json --out ${OUT}/two_clouds.png)
vkclouds_cli_test(sky_cloud_field 0 "last frame: 64 clouds, 0 culled" ${SKY} --headless --width 320 --height 180
                  --frames 3 --scene ${PROJECT_SOURCE_DIR}/samples/scenes/cumulus_field.json --out ${OUT}/cumulus_field.png)
vkclouds_cli_test(sky_cloud_field_validation 0 "validation: 0 error\\(s\\), 0 warning\\(s\\)" ${SKY} --headless --validation
                  --width 160 --height 90 --frames 2 --scene ${PROJECT_SOURCE_DIR}/samples/scenes/cumulus_field.json
                  --out ${OUT}/cumulus_field_small.png)
vkclouds_cli_test(sky_interpenetrating_validation 0 "validation: 0 error\\(s\\), 0 warning\\(s\\)" ${SKY} --headless --validation
                  --width 96 --height 64 --frames 3 --scene ${DATA}/scene_interpenetrating.json --out ${OUT}/interpenetrating.png)
vkclouds_cli_test(sky_crowded_field 2 "only [0-9]+ of 64 clouds fit the 1000 x 1000 m area" ${SKY} --headless
                  --scene ${DATA}/scene_crowded_field.json)
vkclouds_cli_test(sky_knobs 0 "samples/voxel 3.00, max steps 77, light scale 0.25, light update 0.000 s over 5 frame.s., density radius 2, light cells up to 1.50 optical depths, render scale 1.00 .full up to 4096 px., jitter off.*inter-cloud shadows off"
                  ${SKY} --headless --width 48 --height 32 --samples-per-voxel 3 --max-steps 77 --light-scale 0.25
                  --light-interval 0 --light-frames 5 --density-radius 2 --light-cell-depth 1.5 --render-scale 1 --full-resolution-pixels 4096 --no-jitter
                  --no-inter-cloud-shadows
                  --out ${OUT}/knobs.png)
add_test(NAME cli.sky_static_density COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_static_density.sh ${SKY}
         ${SYSTEM_PYTHON} ${OUT}/gpu_density.npy ${OUT})
set_tests_properties(cli.sky_static_density PROPERTIES FIXTURES_REQUIRED gpu_dump LABELS cli)
# What tools/reference/ renders: each cloud's density as the last frame marched it, its box, optics, camera and sun.
vkclouds_cli_test(sky_dump_clouds 0 "wrote 1 cloud\\(s\\) and reference.json" ${SKY} --headless --width 64 --height 40
                  --frames 2 --out ${OUT}/dump_clouds.png --dump-clouds ${OUT}/dump_clouds)
set_tests_properties(cli.sky_dump_clouds PROPERTIES FIXTURES_SETUP reference_dump)
add_test(NAME cli.sky_dump_clouds_read COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_reference_dump.py
         ${OUT}/dump_clouds 64,64,64)
set_tests_properties(cli.sky_dump_clouds_read PROPERTIES FIXTURES_REQUIRED reference_dump LABELS cli)
add_test(NAME cli.reference_compare COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_compare.py
         ${PROJECT_SOURCE_DIR}/tools/reference/compare.py)
set_tests_properties(cli.reference_compare PROPERTIES LABELS cli)
# The clouds against committed Mitsuba references (docs/testing.md, "Accuracy against a path tracer").
add_test(NAME cli.reference_error COMMAND ${SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_reference_error.py ${SKY}
         ${PROJECT_SOURCE_DIR}/tools/reference/scene_set.py ${DATA}/reference)
set_tests_properties(cli.reference_error PROPERTIES LABELS cli)
vkclouds_cli_test(sky_dump_turned_cloud 2 "clouds\\[0\\] is shown turned or mirrored" ${SKY} --headless --width 32
                  --height 32 --cloud ${DATA}/cloud_turned.json --dump-clouds ${OUT}/dump_turned)
add_test(NAME cli.sky_time_lapse COMMAND ${CMAKE_COMMAND} -DSKY=${SKY} -DDIR=${OUT}/time_lapse
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_time_lapse.cmake)
set_tests_properties(cli.sky_time_lapse PROPERTIES LABELS cli)
add_test(NAME cli.sky_frame_times COMMAND ${CMAKE_COMMAND} -DSKY=${SKY} -DCSV=${OUT}/frame_times.csv
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_frame_times.cmake)
set_tests_properties(cli.sky_frame_times PROPERTIES LABELS cli)

# The public API (vkclouds::clouds) on a device it is lent: requirements, misuse, the raw path.
vkclouds_test(api_tests SOURCES api/api_edit_test.cpp api/api_misuse_test.cpp api/api_render_test.cpp api/api_scene_test.cpp api/api_field_test.cpp
                api/api_light_resolution_test.cpp api/api_tiny_copies_test.cpp LIBS test_support sky_scene_lib LABELS gpu)

# The example in docs/integration.md is the host sample's clouds_example.cpp, which the sample compiles.
add_test(NAME docs.integration_example
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/integration.md
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/samples/host_engine/clouds_example.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_example.cmake)
set_tests_properties(docs.integration_example PROPERTIES LABELS cpu)

# A project of its own (samples/host_engine) built against `cmake --install` of this build, and run.
set(CONSUMER_FLAGS "")
if(VKCLOUDS_SANITIZE)
  set(CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME consumer.install_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/consumer "${CONSUMER_FLAGS}")
set_tests_properties(consumer.install_tree PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "consumer: built and ran")

# host_engine's command line: bad input exits with code 2 and says why.
set(HOST $<TARGET_FILE:host_engine>)
vkclouds_cli_test(host_unknown_flag 2 "unknown argument '--colour'" ${HOST} --colour red)
vkclouds_cli_test(host_bad_width 2 "--width must be a whole number in \\[16, 4096\\], got 'wide'" ${HOST} --width wide)
vkclouds_cli_test(host_bad_clouds 2 "--clouds must be all, example or none" ${HOST} --clouds some)
vkclouds_cli_test(host_missing_value 2 "--frames needs a value" ${HOST} --frames)
vkclouds_cli_test(host_missing_folder 2 "--out '/nonexistent/dir/x.png': the folder '/nonexistent/dir' does not exist"
                  ${HOST} --frames 1 --width 32 --height 32 --out /nonexistent/dir/x.png)
vkclouds_cli_test(host_unwritable 2 "could not write '/dev/full' \\(No space left on device\\)" ${HOST} --frames 1 --width 32 --height 32 --out /dev/full)
add_test(NAME consumer.subdirectory
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_subdirectory.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/subdirectory)
set_tests_properties(consumer.subdirectory PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "subdirectory: configured")
add_test(NAME consumer.library COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_library.sh $<TARGET_FILE:vkclouds>)
set_tests_properties(consumer.library PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "needs no Vulkan loader")
