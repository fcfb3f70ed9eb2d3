#pragma once
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/clouds_interface.h"

namespace bench {
// SPIR-V of tools/cloud_bench/shaders/*.glsl (the benchmark baselines).
std::span<const std::uint32_t> benchShader(std::string_view name);
}  // namespace bench
