#!/usr/bin/env bash
# What libvkclouds.so shows a host: it exports the vkclouds API and nothing of its internals, and it calls no
# Vulkan command of its own (no undefined vk* symbol, no libvulkan dependency): every command goes through the
# host's vkGetInstanceProcAddr. Usage: check_library.sh LIBRARY
set -euo pipefail
library=$1
undefined=$(nm -D --undefined-only "$library" | awk '{print $NF}' | grep '^vk' || true)
if [ -n "$undefined" ]; then
  echo "library: $library calls Vulkan commands through the loader: $undefined"
  exit 1
fi
if readelf -d "$library" | grep -q 'NEEDED.*libvulkan'; then
  echo "library: $library depends on the Vulkan loader"
  exit 1
fi
# Defined, exported C++ symbols, demangled: all in namespace vkclouds (the standard library's inline
# instantiations that the API's signatures bring, std::..., are the only others allowed).
foreign=$(nm -DC --defined-only "$library" | cut -d' ' -f3- | grep -Ev '^(vkclouds::|std::|void std::|(vtable|typeinfo( name)?) for std::|operator|_)' || true)
if [ -n "$foreign" ]; then
  echo "library: $library exports more than the API:"
  echo "$foreign"
  exit 1
fi
echo "library: $library exports $(nm -DC --defined-only "$library" | grep -c 'vkclouds::') API symbols and needs no Vulkan loader"
