#!/usr/bin/env bash
# The install tree as a game engine sees it: installs the built vkclouds into a fresh prefix, builds
# samples/host_engine as a project of its own against it (find_package(vkclouds)) and runs it.
# Usage: run_consumer.sh BUILD_DIR SOURCE_DIR WORK_DIR [CXX_FLAGS]
# CXX_FLAGS: for the host's compile and link, as the library was built (a sanitized vkclouds needs a sanitized host).
set -euo pipefail
build=$(realpath "$1") source=$(realpath "$2") work=$(realpath -m "$3") flags=${4:-}
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
unexpected=$(find "$work/prefix/include" -type f ! -path "*/include/vkclouds/*")
if [ -n "$unexpected" ]; then
  echo "consumer: the install tree has headers outside include/vkclouds: $unexpected"
  exit 1
fi
cmake -S "$source/samples/host_engine" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
libraries=$(ldd "$work/build/host_engine")  # whole, before grep: grep -q would cut ldd's pipe short
if ! grep -q "$work/prefix/.*libvkclouds" <<< "$libraries"; then
  echo "consumer: host_engine does not load the installed libvkclouds:"
  echo "$libraries"
  exit 1
fi
"$work/build/host_engine" --validation --width 96 --height 54 --frames 6 --out "$work/host_engine.png"
echo "consumer: built and ran against $work/prefix"
