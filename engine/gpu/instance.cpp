#include "engine/gpu/instance.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/gpu/vk_check.h"

namespace engine {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// The loader's first calls fail for a broken driver or layer manifest too, with results that would mislead
// (VK_ERROR_OUT_OF_HOST_MEMORY for a manifest that is not JSON): say where to look instead.
void checkLoaderCall(VkResult result, const char* call) {
  if (result == VK_SUCCESS || result == VK_INCOMPLETE) return;
  std::string message = std::string("the Vulkan loader failed in ") + call + " (" + vkResultName(result) +
                        "): a driver or layer manifest is probably broken";
  for (const char* variable : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES", "VK_LAYER_PATH"})
    if (const char* value = std::getenv(variable); value && *value) message += std::string(", ") + variable + "=" + value;
  throw std::runtime_error(message + " (the system's are in /usr/share/vulkan/icd.d and explicit_layer.d)");
}

bool hasLayer(const char* name) {
  uint32_t count = 0;
  checkLoaderCall(vkEnumerateInstanceLayerProperties(&count, nullptr), "vkEnumerateInstanceLayerProperties");
  std::vector<VkLayerProperties> layers(count);
  checkLoaderCall(vkEnumerateInstanceLayerProperties(&count, layers.data()), "vkEnumerateInstanceLayerProperties");
  layers.resize(count);
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& layer) { return std::strcmp(layer.layerName, name) == 0; });
}

bool hasExtension(const char* name) {
  uint32_t count = 0;
  checkLoaderCall(vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr), "vkEnumerateInstanceExtensionProperties");
  std::vector<VkExtensionProperties> extensions(count);
  checkLoaderCall(vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data()),
                  "vkEnumerateInstanceExtensionProperties");
  extensions.resize(count);
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  log->record(error ? ValidationLog::Severity::Error : ValidationLog::Severity::Warning,
              data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;  // never abort the call: the test decides what a message means
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onValidationMessage;
  info.pUserData = log;
  return info;
}

}  // namespace

Instance::Instance(const InstanceOptions& options)
    : log_(options.log ? options.log : std::make_shared<ValidationLog>()) {
  std::vector<const char*> extensions;
  for (const std::string& extension : options.extensions) extensions.push_back(extension.c_str());
  debugUtils_ = hasExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debugUtils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  std::vector<const char*> layers;
  if (options.validation) {
    if (!hasLayer(kValidationLayer))
      throw std::runtime_error(std::string("validation was requested but the layer ") + kValidationLayer +
                               " is not installed (Debian: apt install vulkan-validationlayers)");
    if (!debugUtils_)
      throw std::runtime_error("validation was requested but VK_EXT_debug_utils is missing, so messages cannot be "
                               "collected");
    layers.push_back(kValidationLayer);
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = options.applicationName.c_str();
  app.pEngineName = "vkclouds";
  app.apiVersion = VK_API_VERSION_1_3;

  // Synchronization validation is off by default in the layer; this turns it on.
  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  // Chaining a messenger into the create info also reports instance creation itself.
  VkDebugUtilsMessengerCreateInfoEXT messenger = messengerInfo(log_.get());
  messenger.pNext = &features;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = options.validation ? &messenger : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw std::runtime_error("no Vulkan driver found: vkCreateInstance returned VK_ERROR_INCOMPATIBLE_DRIVER "
                             "(Debian: apt install mesa-vulkan-drivers for the lavapipe CPU driver)");
  VK_CHECK(result);

  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    VkDebugUtilsMessengerCreateInfoEXT standalone = messengerInfo(log_.get());
    VK_CHECK(create(instance_, &standalone, nullptr, &messenger_));
  }
}

Instance::~Instance() {
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
  }
  vkDestroyInstance(instance_, nullptr);
}

}  // namespace engine
