#pragma once
// SPIR-V of the clouds module's shaders, embedded at build time.
#include <cstdint>
#include <span>
#include <string_view>

namespace clouds {

// `name` is the shader file name without ".glsl", e.g. "ca_step.comp".
std::span<const std::uint32_t> cloudShader(std::string_view name);

}  // namespace clouds
