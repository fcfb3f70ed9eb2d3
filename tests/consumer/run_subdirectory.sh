#!/usr/bin/env bash
# vkclouds used from source by another project (add_subdirectory): configures a project that adds it and
# samples/host_engine. Used this way vkclouds builds the module alone, so the configuration must not need
# the samples' packages (GLFW, tinygltf, nlohmann-json, CLI11, stb): the check is that it defines
# vkclouds::clouds and no sample or test target. (The full build of that project is what consumer.install_tree
# and the main build already compile.)
# Usage: run_subdirectory.sh SOURCE_DIR WORK_DIR
set -euo pipefail
source=$(realpath "$1") work=$(realpath -m "$2")
rm -rf "$work"
mkdir -p "$work/project"
cat > "$work/project/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(game LANGUAGES CXX)
add_subdirectory("$source" vkclouds)
add_subdirectory("$source/samples/host_engine" host_engine)
foreach(target vkclouds::clouds host_engine)
  if(NOT TARGET \${target})
    message(FATAL_ERROR "no target \${target}")
  endif()
endforeach()
foreach(target sky_scene engine cloudsim api_tests)
  if(TARGET \${target})
    message(FATAL_ERROR "\${target} is defined: add_subdirectory should build the module alone")
  endif()
endforeach()
CMAKE
cmake -S "$work/project" -B "$work/build" -G Ninja > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
echo "subdirectory: configured vkclouds::clouds and host_engine alone"
