#include "engine/platform/executable_path.h"

#include <system_error>

namespace engine {

std::filesystem::path executableDirectory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

}  // namespace engine
