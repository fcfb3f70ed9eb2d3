#!/usr/bin/env bash
# An output in a folder the user may not write in is refused before the work,
# with exit code 2 and the reason. Root writes anywhere, so as root the program
# runs as nobody (setpriv), from a copy in a temporary folder nobody can reach
# (the build may sit where nobody cannot), against a folder only root may write in.
# usage: check_read_only_folder.sh EXPECT_SH SKY_SCENE
set -eu
expect=$1 sky=$2
work=$(mktemp -d /tmp/vkclouds_read_only.XXXXXX)
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
folder=$work/read_only
mkdir "$folder"
run=()
if [ "$(id -u)" -eq 0 ]; then
  mkdir "$work/bin"
  cp "$sky" "$(dirname "$sky")/terrain.glb" "$work/bin/"
  for library in $(ldd "$sky" | awk '/libvkclouds/ { print $3 }'); do cp "$library" "$work/bin/"; done
  chmod -R a+rX "$work/bin"
  sky=$work/bin/$(basename "$sky")
  run=(setpriv --reuid=65534 --regid=65534 --clear-groups env HOME="$work" LD_LIBRARY_PATH="$work/bin")
else
  chmod 555 "$folder"
fi
"$expect" 2 "--out '$folder/sky.png': cannot write in '$folder' \(Permission denied\)" \
  "${run[@]}" "$sky" --headless --no-clouds --width 32 --height 32 --out "$folder/sky.png"
test ! -e "$folder/sky.png"
