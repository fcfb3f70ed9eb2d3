# The loaders' fuzz targets (libFuzzer, with AddressSanitizer and UndefinedBehaviorSanitizer): a project of its
# own, built with clang from the loaders' sources alone (scripts/fuzz.sh configures and runs it; docs/testing.md).
cmake_minimum_required(VERSION 3.22)
project(vkclouds_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_compile_options(-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
add_link_options(-fsanitize=fuzzer,address,undefined)

function(fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${ROOT} ${ROOT}/modules/clouds/include)
  target_link_libraries(${name} PRIVATE glm::glm nlohmann_json::nlohmann_json)
endfunction()

fuzz_target(npy_fuzz npy_fuzz.cpp ${ROOT}/engine/scene/npy.cpp ${ROOT}/engine/scene/npy_header.cpp
            ${ROOT}/engine/platform/file_input.cpp ${ROOT}/engine/platform/file_output.cpp)
fuzz_target(scene_fuzz scene_fuzz.cpp ${ROOT}/engine/scene/scene_file.cpp ${ROOT}/engine/scene/json_object.cpp
            ${ROOT}/engine/scene/camera.cpp ${ROOT}/engine/scene/environment.cpp ${ROOT}/engine/platform/file_input.cpp)
fuzz_target(gltf_fuzz gltf_fuzz.cpp ${ROOT}/engine/scene/gltf_loader.cpp ${ROOT}/engine/scene/gltf_file.cpp ${ROOT}/engine/scene/gltf_accessors.cpp
            ${ROOT}/engine/scene/gltf_materials.cpp ${ROOT}/engine/scene/gltf_lod.cpp ${ROOT}/engine/scene/mesh.cpp
            ${ROOT}/engine/platform/file_input.cpp)
target_link_libraries(gltf_fuzz PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
fuzz_target(cloud_fuzz cloud_fuzz.cpp ${ROOT}/modules/clouds/io/cloud_json.cpp ${ROOT}/modules/clouds/io/ca_io.cpp
            ${ROOT}/modules/clouds/sim/ca_config.cpp ${ROOT}/modules/clouds/sim/ca_state.cpp
            ${ROOT}/modules/clouds/sim/probability_field.cpp ${ROOT}/modules/clouds/render/cloud_quality.cpp
            ${ROOT}/modules/clouds/light/scattering.cpp ${ROOT}/engine/scene/json_object.cpp ${ROOT}/engine/scene/npy.cpp
            ${ROOT}/engine/scene/npy_header.cpp ${ROOT}/engine/platform/file_input.cpp ${ROOT}/engine/platform/file_output.cpp)
target_include_directories(cloud_fuzz PRIVATE ${ROOT}/modules/clouds/shaders ${ROOT}/engine/shaders)
