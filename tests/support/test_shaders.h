#pragma once
#include <cstdint>
#include <span>
#include <string_view>

namespace tests {
// SPIR-V of tests/shaders/*.glsl, embedded at build time.
std::span<const std::uint32_t> testShader(std::string_view name);
}  // namespace tests
