#include "engine/scene/npy_header.h"

#include <cctype>

#include "engine/core/input_error.h"

namespace engine {
namespace {

class Cursor {
 public:
  Cursor(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ": .npy header: " + what + " at byte " + std::to_string(at_));
  }
  void skipSpace() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool peek(char c) {
    skipSpace();
    return at_ < text_.size() && text_[at_] == c;
  }
  void expect(char c) {
    if (!peek(c)) fail(std::string("expected '") + c + "'");
    ++at_;
  }
  bool accept(char c) {
    if (!peek(c)) return false;
    ++at_;
    return true;
  }
  std::string quoted() {
    skipSpace();
    if (at_ >= text_.size() || (text_[at_] != '\'' && text_[at_] != '"')) fail("expected a quoted string");
    const char quote = text_[at_++];
    const std::size_t end = text_.find(quote, at_);
    if (end == std::string_view::npos) fail("unterminated string");
    std::string value(text_.substr(at_, end - at_));
    at_ = end + 1;
    return value;
  }
  bool boolean() {
    skipSpace();
    for (const auto& [word, value] : {std::pair<std::string_view, bool>{"True", true}, {"False", false}})
      if (text_.substr(at_, word.size()) == word) {
        at_ += word.size();
        return value;
      }
    fail("expected True or False");
  }
  uint64_t dimension() {
    skipSpace();
    if (accept('-')) fail("a negative dimension");
    const std::size_t start = at_;
    uint64_t value = 0;
    while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) {
      if (at_ - start >= 18) fail("a dimension of more than 18 digits");
      value = value * 10 + static_cast<uint64_t>(text_[at_++] - '0');
    }
    if (at_ == start) fail("expected a dimension");
    return value;
  }
  bool atEnd() {
    skipSpace();
    return at_ == text_.size();
  }

 private:
  std::string_view text_;
  const std::string& name_;
  std::size_t at_ = 0;
};

}  // namespace

NpyHeader parseNpyHeader(std::string_view header, const std::string& name) {
  Cursor cursor(header, name);
  NpyHeader result;
  bool descr = false, order = false, shape = false;
  cursor.expect('{');
  while (!cursor.accept('}')) {
    const std::string key = cursor.quoted();
    cursor.expect(':');
    bool* seen = key == "descr" ? &descr : key == "fortran_order" ? &order : key == "shape" ? &shape : nullptr;
    if (seen == nullptr) cursor.fail("unknown key '" + key + "'");
    if (*seen) cursor.fail("key '" + key + "' given twice");
    *seen = true;
    if (key == "descr") {
      result.dtype = cursor.quoted();
    } else if (key == "fortran_order") {
      result.fortranOrder = cursor.boolean();
    } else {
      cursor.expect('(');
      while (!cursor.accept(')')) {
        result.shape.push_back(cursor.dimension());
        if (!cursor.accept(',') && !cursor.peek(')')) cursor.fail("expected ',' or ')' in the shape");
      }
    }
    if (!cursor.accept(',') && !cursor.peek('}')) cursor.fail("expected ',' or '}'");
  }
  if (!cursor.atEnd()) cursor.fail("text after the dict");
  if (!descr || !order || !shape)
    throw InputError(name + ": .npy header lacks '" + std::string(!descr ? "descr" : !order ? "fortran_order" : "shape") + "'");
  return result;
}

}  // namespace engine
