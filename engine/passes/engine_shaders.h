#pragma once
// SPIR-V of the engine's shaders, embedded at build time (cmake/Shaders.cmake).
#include <cstdint>
#include <span>
#include <string_view>

namespace engine {

// `name` is the shader file name without ".glsl", e.g. "tonemap.frag".
std::span<const std::uint32_t> engineShader(std::string_view name);

}  // namespace engine
