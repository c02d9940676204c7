#!/usr/bin/env bash
# Builds a plugin project out of tree against an installed swarmform (docs/plugins.md):
#   scripts/build_plugin.sh SOURCE_DIR PREFIX BUILD_DIR
# SOURCE_DIR holds the plugin's CMakeLists.txt (find_package(swarmform) + swarmform_add_plugin);
# PREFIX is where `cmake --install` put swarmform; the libraries land in BUILD_DIR.
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 SOURCE_DIR PREFIX BUILD_DIR" >&2
  exit 2
fi
prefix=$(cd "$2" && pwd)
cmake -S "$1" -B "$3" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$3" -j2
