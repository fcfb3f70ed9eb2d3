#pragma once
// SPIR-V of the shaders every drawing module may share (the full-screen
// triangle), embedded in the engine core at build time (cmake/Shaders.cmake).
#include <cstdint>
#include <span>
#include <string_view>

namespace engine {

// `name` is the shader file name without ".glsl", e.g. "fullscreen.vert".
std::span<const std::uint32_t> coreShader(std::string_view name);

}  // namespace engine
