#pragma once
// The header of a .npy file: a Python dict literal such as
//   {'descr': '<f4', 'fortran_order': False, 'shape': (2, 3, 4), }
// read by a small parser (linear in the header, no regular expressions:
// std::regex recursed out of the stack on headers of tens of KB) that
// accepts exactly the three keys numpy writes, once each.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace engine {

struct NpyHeader {
  std::string dtype;
  bool fortranOrder = false;
  std::vector<uint64_t> shape;
};

// Throws InputError starting with `name` and saying what is wrong (a missing,
// repeated or unknown key, a negative or over-long dimension, ...).
NpyHeader parseNpyHeader(std::string_view header, const std::string& name);

}  // namespace engine
