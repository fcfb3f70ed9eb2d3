# The sky scene, as a library (the image tests render it too) and the executable.
add_library(sky_scene_lib STATIC sky_scene/clouds_adapter.cpp sky_scene/sky_app.cpp sky_scene/sky_options.cpp sky_scene/scene_loader.cpp
                              sky_scene/sky_renderer.cpp sky_scene/sky_report.cpp sky_scene/scene_editor.cpp sky_scene/scene_saver.cpp
                              sky_scene/pass_history.cpp sky_scene/reference_dump.cpp sky_scene/frame_times.cpp)
# The clouds through their public API only (vkclouds::clouds, and the JSON helper for scene files).
target_link_libraries(sky_scene_lib PUBLIC engine vkclouds::clouds vkclouds::clouds_json PRIVATE engine_cli glfw)
vkclouds_warnings(sky_scene_lib)
# The window with its tuning panel: the only part that links Dear ImGui (the headless path never does).
add_library(sky_scene_window STATIC sky_scene/sky_window.cpp sky_scene/sky_panel.cpp)
target_link_libraries(sky_scene_window PUBLIC sky_scene_lib engine_ui PRIVATE PkgConfig::IMGUI glfw)
vkclouds_warnings(sky_scene_window)
add_executable(sky_scene sky_scene/main.cpp)
target_link_libraries(sky_scene PRIVATE sky_scene_window)
vkclouds_warnings(sky_scene)
add_dependencies(sky_scene terrain_asset)

add_subdirectory(host_engine)
