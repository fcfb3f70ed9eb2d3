#include "modules/clouds/api/api_errors.h"

#include <new>
#include <stdexcept>

#include "engine/core/input_error.h"
#include "engine/gpu/memory.h"
#include "engine/gpu/vk_check.h"

namespace clouds::api {

vkclouds::Error guarded(const char* where, const std::function<void()>& body) noexcept {
  using vkclouds::ErrorCode;
  auto error = [where](ErrorCode code, const char* what) { return vkclouds::Error{code, what, where}; };
  try {
    body();
    return vkclouds::Error{ErrorCode::None, "", where};
  } catch (const engine::InputError& e) {
    return error(ErrorCode::InvalidArgument, e.what());
  } catch (const std::invalid_argument& e) {
    return error(ErrorCode::InvalidArgument, e.what());
  } catch (const UsageError& e) {
    return error(ErrorCode::InvalidUsage, e.what());
  } catch (const MissingFeatureError& e) {
    return error(ErrorCode::MissingFeature, e.what());
  } catch (const engine::VulkanError& e) {
    const bool memory = e.result() == VK_ERROR_OUT_OF_DEVICE_MEMORY || e.result() == VK_ERROR_OUT_OF_HOST_MEMORY;
    return error(memory ? ErrorCode::OutOfMemory : ErrorCode::VulkanError, e.what());
  } catch (const engine::OutOfDeviceMemoryError& e) {
    return error(ErrorCode::OutOfMemory, e.what());
  } catch (const std::bad_alloc&) {
    return error(ErrorCode::OutOfMemory, "host memory ran out");
  } catch (const std::logic_error& e) {
    // The module's own consistency checks (a render-graph or pipeline misuse): a bug, reported as such.
    return error(ErrorCode::InvalidUsage, (std::string("internal check failed: ") + e.what()).c_str());
  } catch (const std::exception& e) {
    return error(ErrorCode::VulkanError, e.what());
  } catch (...) {
    return error(ErrorCode::VulkanError, "an unknown exception");
  }
}

}  // namespace clouds::api
