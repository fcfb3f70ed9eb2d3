#include "tools/cloud_bench/comparison.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include "engine/core/input_error.h"

namespace bench {

std::vector<uint32_t> readSpirvFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw engine::InputError("cannot open the SPIR-V file '" + file + "'");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty() || bytes.size() % 4 != 0)
    throw engine::InputError("'" + file + "' is not SPIR-V (" + std::to_string(bytes.size()) +
                             " bytes, not a whole number of 32-bit words)");
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (words[0] != 0x07230203u) throw engine::InputError("'" + file + "' is not SPIR-V (bad magic number)");
  return words;
}

Comparison compared(const std::string& file, const std::vector<std::vector<double>>& times, bool agrees) {
  return {file, summarise(times[1]), summarise(times[0]), medianRatio(times[1], times[0]), agrees};
}

}  // namespace bench
