#pragma once
// vkclouds: what the shared library exports. Everything else in it is hidden,
// so a host's own symbols never clash with the module's internals.
#if defined(_WIN32)
#define VKCLOUDS_API
#else
#define VKCLOUDS_API __attribute__((visibility("default")))
#endif
