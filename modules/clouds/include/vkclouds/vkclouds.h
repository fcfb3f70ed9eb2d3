#pragma once
// vkclouds: dynamic clouds for a Vulkan engine. See docs/integration.md.
#include "vkclouds/cloud.h"
#include "vkclouds/cloud_field.h"
#include "vkclouds/context.h"
#include "vkclouds/error.h"
#include "vkclouds/frame.h"
