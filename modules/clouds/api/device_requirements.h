#pragma once
// What the clouds module needs of a host's device, checked at context
// creation so that a host learns every missing piece by name at once.
#include <string>
#include <vector>

#include "vkclouds/context.h"

namespace clouds::api {

// One line per requirement (the text of vkclouds::Context::requirements()).
std::vector<std::string> deviceRequirements();

// What `host` lacks of deviceRequirements(), one entry each; empty when it has everything.
// Null handles are reported too.
std::vector<std::string> missingRequirements(const vkclouds::HostDevice& host);

// Whether the host enabled the device extension `name`.
bool hasExtension(const vkclouds::HostDevice& host, const char* name);

}  // namespace clouds::api
