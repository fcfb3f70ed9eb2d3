cmake_minimum_required(VERSION 3.25)
project(vkclouds VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VKCLOUDS_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything built here (scripts/sanitize.sh; docs/testing.md).
# Undefined behaviour aborts rather than being reported and passed over, so a test cannot pass through it.
option(VKCLOUDS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(VKCLOUDS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Used from another project (add_subdirectory), vkclouds builds the clouds module alone by default:
# then it needs only Vulkan, GLM and glslang.
option(VKCLOUDS_BUILD_SAMPLES "Build the engine's scene and platform layers, the samples and the tools" ${PROJECT_IS_TOP_LEVEL})
option(VKCLOUDS_BUILD_TESTS "Build the test suite (needs the samples)" ${PROJECT_IS_TOP_LEVEL})
if(VKCLOUDS_BUILD_TESTS AND NOT VKCLOUDS_BUILD_SAMPLES)
  message(FATAL_ERROR "VKCLOUDS_BUILD_TESTS needs VKCLOUDS_BUILD_SAMPLES (the tests render the samples)")
endif()

# Every dependency is a Debian 12 package; scripts/install_deps.sh installs them.
find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
if(VKCLOUDS_BUILD_SAMPLES)
  find_package(glfw3 REQUIRED)
  find_package(TinyGLTF REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)  # Debian builds stb as libstb
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)  # libimgui-dev: Dear ImGui with its backends
endif()

# The clouds module is a shared library built from the static internals.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

include(cmake/Warnings.cmake)
include(cmake/Shaders.cmake)

# Executables land in one folder so tools, assets and tests find each other.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_subdirectory(engine)
add_subdirectory(modules/clouds)
if(VKCLOUDS_BUILD_SAMPLES)
  add_subdirectory(samples)
  add_subdirectory(tools)
endif()

if(VKCLOUDS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
