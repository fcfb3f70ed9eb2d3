#pragma once
#include <filesystem>

namespace engine {

// The folder of the running executable (assets built next to it are found
// from there, whatever the working directory).
std::filesystem::path executableDirectory();

}  // namespace engine
