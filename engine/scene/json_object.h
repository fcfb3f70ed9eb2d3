#pragma once
// Typed, range-checked reading of JSON objects for scene and cloud files.
// Every error is an InputError naming the file, the key path, the value and
// what was expected; unknown keys are errors too (a typo must not be ignored).
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace engine {

class JsonObject {
 public:
  // `where` prefixes messages, e.g. "scene.json: camera".
  JsonObject(const nlohmann::json& value, std::string where);

  const std::string& where() const { return where_; }
  const nlohmann::json& value() const { return value_; }
  bool has(std::string_view key) const { return value_.contains(key); }
  void allowKeys(std::span<const std::string_view> keys) const;
  void allowKeys(std::initializer_list<std::string_view> keys) const { allowKeys(std::span(keys.begin(), keys.size())); }

  double number(std::string_view key, double fallback, double min, double max) const;
  std::optional<double> optionalNumber(std::string_view key, double min, double max) const;
  int integer(std::string_view key, int fallback, int min, int max) const;
  uint32_t unsignedInteger(std::string_view key, uint32_t fallback) const;  // [0, 2^32 - 1], e.g. a seed
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  // One of `choices`.
  std::string choice(std::string_view key, const std::string& fallback, std::initializer_list<std::string_view> choices) const;
  glm::vec3 vec3(std::string_view key, glm::vec3 fallback, float min, float max) const;
  std::vector<double> numbers(std::string_view key, double min, double max) const;  // empty when absent
  JsonObject object(std::string_view key) const;
  std::vector<JsonObject> objects(std::string_view key) const;  // an array of objects; empty when absent

  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

 private:
  const nlohmann::json& at(std::string_view key) const;
  std::string path(std::string_view key) const;

  const nlohmann::json& value_;
  std::string where_;
};

// The deepest nesting a document may have. Deeper ones are refused while
// parsing, before they are built: walking, copying or destroying a document
// nested 10^5 deep overflows the stack.
inline constexpr int kMaxJsonDepth = 64;

// Parses `text` (`where` names it in errors); InputError when it is not valid
// JSON, nests deeper than kMaxJsonDepth or holds a number a double cannot
// (1e400): every parser exception becomes an input error.
nlohmann::json parseJson(const std::string& text, const std::string& where);
// The largest JSON file read (a scene of thousands of clouds is a few MB).
inline constexpr std::uintmax_t kMaxJsonFileBytes = 64u << 20;
// The same for a whole file; InputError too when it is not a regular file (file_input.h), is larger than
// kMaxJsonFileBytes, holds a NUL byte or cannot be read.
nlohmann::json readJsonFile(const std::string& file);

// For writers: a float as the shortest decimal that reads back as the same float (0.4f is written 0.4, not
// 0.4000000059604645), and a vector as an array of three such numbers.
nlohmann::json jsonNumber(float value);
nlohmann::json jsonArray(const glm::vec3& value);

}  // namespace engine
