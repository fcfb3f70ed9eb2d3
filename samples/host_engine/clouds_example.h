#pragma once
// The example of docs/integration.md (clouds_example.cpp is that text, checked by a test).
#include <memory>

#include "vkclouds/vkclouds.h"

std::unique_ptr<vkclouds::Context> createClouds(const vkclouds::HostDevice& device);
bool drawClouds(vkclouds::Context& clouds, VkCommandBuffer cmd, double seconds, const vkclouds::View& view,
                const vkclouds::Targets& targets);
