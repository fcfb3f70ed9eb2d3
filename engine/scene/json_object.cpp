#include "engine/scene/json_object.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/input_error.h"
#include "engine/platform/file_input.h"

namespace engine {
namespace {

std::string describe(const nlohmann::json& value) {
  std::string text = value.dump();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

std::string rangeText(double min, double max) {
  auto format = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "between " + format(min) + " and " + format(max);
}

}  // namespace

JsonObject::JsonObject(const nlohmann::json& value, std::string where) : value_(value), where_(std::move(where)) {
  if (!value_.is_object()) throw InputError(where_ + ": expected a JSON object, got " + describe(value_));
}

std::string JsonObject::path(std::string_view key) const { return where_ + "." + std::string(key); }

void JsonObject::fail(std::string_view key, const std::string& problem) const {
  throw InputError(path(key) + ": " + problem);
}

const nlohmann::json& JsonObject::at(std::string_view key) const { return value_.at(std::string(key)); }

void JsonObject::allowKeys(std::span<const std::string_view> keys) const {
  for (const auto& [key, unused] : value_.items()) {
    bool known = false;
    std::string list;
    for (std::string_view k : keys) {
      known = known || k == key;
      list += (list.empty() ? "" : ", ") + std::string(k);
    }
    if (!known) throw InputError(where_ + ": unknown key '" + key + "' (known keys: " + list + ")");
  }
}

std::optional<double> JsonObject::optionalNumber(std::string_view key, double min, double max) const {
  if (!has(key)) return std::nullopt;
  const nlohmann::json& v = at(key);
  if (!v.is_number()) fail(key, "expected a number " + rangeText(min, max) + ", got " + describe(v));
  const double number = v.get<double>();
  if (!std::isfinite(number) || number < min || number > max)
    fail(key, describe(v) + " is out of range: expected a number " + rangeText(min, max));
  return number;
}

double JsonObject::number(std::string_view key, double fallback, double min, double max) const {
  return optionalNumber(key, min, max).value_or(fallback);
}

int JsonObject::integer(std::string_view key, int fallback, int min, int max) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = at(key);
  if (!v.is_number_integer()) fail(key, "expected an integer " + rangeText(min, max) + ", got " + describe(v));
  const auto number = v.get<long long>();
  if (number < min || number > max) fail(key, describe(v) + " is out of range: expected an integer " + rangeText(min, max));
  return static_cast<int>(number);
}

uint32_t JsonObject::unsignedInteger(std::string_view key, uint32_t fallback) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = at(key);
  // A whole number: 5.0 is taken, 5.5 is refused rather than cut to 5.
  const double number = v.is_number() ? v.get<double>() : -1.0;
  if (!v.is_number() || number != std::floor(number) || number < 0.0 || number > 4294967295.0)
    fail(key, "expected a whole number in [0, 4294967295], got " + describe(v));
  return static_cast<uint32_t>(number);
}

bool JsonObject::boolean(std::string_view key, bool fallback) const {
  if (!has(key)) return fallback;
  if (!at(key).is_boolean()) fail(key, "expected true or false, got " + describe(at(key)));
  return at(key).get<bool>();
}

std::string JsonObject::string(std::string_view key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  if (!at(key).is_string()) fail(key, "expected a string, got " + describe(at(key)));
  return at(key).get<std::string>();
}

std::string JsonObject::choice(std::string_view key, const std::string& fallback,
                               std::initializer_list<std::string_view> choices) const {
  const std::string value = string(key, fallback);
  std::string list;
  for (std::string_view c : choices) {
    if (c == value) return value;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  fail(key, "'" + value + "' is not one of: " + list);
}

glm::vec3 JsonObject::vec3(std::string_view key, glm::vec3 fallback, float min, float max) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = at(key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    fail(key, "expected an array of 3 numbers, got " + describe(v));
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    const double c = v[i].get<double>();
    out[i] = static_cast<float>(c);  // compared as stored: 0.001 is in [0.001f, ...]
    if (!std::isfinite(c) || !(out[i] >= min && out[i] <= max))
      fail(key, describe(v) + " is out of range: each component must be " + rangeText(min, max));
  }
  return out;
}

std::vector<double> JsonObject::numbers(std::string_view key, double min, double max) const {
  std::vector<double> out;
  if (!has(key)) return out;
  const nlohmann::json& v = at(key);
  if (!v.is_array()) fail(key, "expected an array of numbers, got " + describe(v));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) fail(key, "element " + std::to_string(i) + " is " + describe(v[i]) + ", not a number");
    const double number = v[i].get<double>();
    if (!std::isfinite(number) || number < min || number > max)
      fail(key, "element " + std::to_string(i) + " = " + describe(v[i]) + " is out of range: expected " + rangeText(min, max));
    out.push_back(number);
  }
  return out;
}

JsonObject JsonObject::object(std::string_view key) const {
  if (!has(key)) fail(key, "is missing");
  return JsonObject(at(key), path(key));
}

std::vector<JsonObject> JsonObject::objects(std::string_view key) const {
  std::vector<JsonObject> out;
  if (!has(key)) return out;
  const nlohmann::json& v = at(key);
  if (!v.is_array()) fail(key, "expected an array of objects, got " + describe(v));
  for (std::size_t i = 0; i < v.size(); ++i) out.emplace_back(v[i], path(key) + "[" + std::to_string(i) + "]");
  return out;
}

namespace {

// `text` with every control character written as \u00XX, fit to quote in a message.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    if (code >= 0x20 && code != 0x7f) {
      out += c;
      continue;
    }
    char escaped[8];
    std::snprintf(escaped, sizeof(escaped), "\\u%04x", code);
    out += escaped;
  }
  return out;
}

bool hasControlCharacter(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

template <typename Input>
nlohmann::json parseChecked(Input&& input, const std::string& where) {
  // Keys seen in each object being parsed: a key given twice would silently keep its last value.
  std::vector<std::set<std::string>> keys;
  const nlohmann::json::parser_callback_t check = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (depth >= kMaxJsonDepth)  // the outermost value is at depth 0
      throw InputError(where + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end && !keys.empty()) keys.pop_back();
    // A control character (\u0000 among them) in a key or a string names nothing a scene holds, and quoted in a
    // message it would reach the terminal raw (a NUL cut the message short).
    if ((event == Event::key || event == Event::value) && parsed.is_string() && hasControlCharacter(parsed.get<std::string>()))
      throw InputError(where + ": the " + (event == Event::key ? "key" : "string") + " '" + printable(parsed.get<std::string>()) +
                       "' holds a control character");
    if (event == Event::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
      throw InputError(where + ": key '" + parsed.get<std::string>() + "' appears twice in one object");
    return true;
  };
  try {
    return nlohmann::json::parse(std::forward<Input>(input), check);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(where + ": invalid JSON: " + error.what());
  }
}

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& where) { return parseChecked(text, where); }

nlohmann::json readJsonFile(const std::string& file) {
  return parseChecked(readTextFile(file, "JSON file", kMaxJsonFileBytes), "'" + file + "'");
}

nlohmann::json jsonNumber(float value) {
  if (!std::isfinite(value)) throw InputError("a value to write is not finite: " + std::to_string(value));
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text) - 1, value).ptr;  // shortest round-trip form
  *end = '\0';
  return std::strtod(text, nullptr);
}

nlohmann::json jsonArray(const glm::vec3& value) { return {jsonNumber(value.x), jsonNumber(value.y), jsonNumber(value.z)}; }

}  // namespace engine
