// Lets one header declare constants and struct layouts for both C++ and GLSL.
// In C++ the GLSL type names (uint, vec4, mat4, ...) are aliases of glm types
// inside the namespace a header opens with SHARED_BEGIN. SHARED_FUNCTION marks
// functions written in the common subset of both languages (unsigned integer
// arithmetic wraps the same way in both), so GPU and CPU compute bit for bit
// the same results.
#ifndef VKCLOUDS_SHARED_INTEROP_H
#define VKCLOUDS_SHARED_INTEROP_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#define SHARED_BEGIN(ns)      \
  namespace ns {              \
  using uint = std::uint32_t; \
  using uvec2 = glm::uvec2;   \
  using uvec3 = glm::uvec3;   \
  using uvec4 = glm::uvec4;   \
  using ivec2 = glm::ivec2;   \
  using ivec4 = glm::ivec4;   \
  using vec2 = glm::vec2;     \
  using vec3 = glm::vec3;     \
  using vec4 = glm::vec4;     \
  using mat4 = glm::mat4;      \
  using glm::floatBitsToUint; \
  using glm::pow;            \
  using glm::roundEven;
#define SHARED_END }
#define SHARED_CONST(type, name, value) inline constexpr type name = value
#define SHARED_FUNCTION inline
#else
#define SHARED_BEGIN(ns)
#define SHARED_END
#define SHARED_CONST(type, name, value) const type name = value
#define SHARED_FUNCTION
#endif

#endif
