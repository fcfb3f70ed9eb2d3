# host_engine: builds inside vkclouds (add_subdirectory from samples/) or on its own against an
# installed vkclouds (cmake -S samples/host_engine -DCMAKE_PREFIX_PATH=<prefix>), as a game would.
cmake_minimum_required(VERSION 3.25)
project(host_engine LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)  # the public headers ask no more of a host
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT TARGET vkclouds::clouds)
  find_package(vkclouds REQUIRED)
endif()
find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HOST_STB REQUIRED IMPORTED_TARGET stb)

add_executable(host_engine main.cpp clouds_example.cpp ground.cpp vulkan_host.cpp)
target_link_libraries(host_engine PRIVATE vkclouds::clouds Vulkan::Vulkan glm::glm PkgConfig::HOST_STB)
target_compile_definitions(host_engine PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
if(COMMAND vkclouds_warnings)
  vkclouds_warnings(host_engine)
endif()
