#!/usr/bin/env bash
# docs/ffi.md's CMake snippet ("Hosted builds: CMake"), built exactly as documented: the
# snippet is cut out of the doc, a project around it (this repository as rho3-t35, main.c as
# my_controller) is configured and built with cmake, and the program runs a round trip.
#
#   bash tests/cmake/run.sh      # CI; needs cmake (apt-get install cmake), cargo, cc
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$root/target/cmake-test
rm -rf "$work" && mkdir -p "$work/src"
ln -s "$root" "$work/src/rho3-t35"
cp "$root/tests/cmake/main.c" "$work/src/main.c"
snippet=$(awk '/^### Hosted builds: CMake/ {s = 1} s && /^```cmake$/ {c = 1; next} c && /^```$/ {exit} c' \
    "$root/docs/ffi.md")
[ -n "$snippet" ] || { echo "cmake: no cmake block under 'Hosted builds: CMake' in docs/ffi.md" >&2; exit 1; }
{
    echo 'cmake_minimum_required(VERSION 3.13)'
    echo 'project(my_controller C)'
    echo 'add_executable(my_controller main.c)'
    echo 'target_link_libraries(my_controller PRIVATE m)'
    printf '%s\n' "$snippet"
} >"$work/src/CMakeLists.txt"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
"$work/build/my_controller" "$root/fixtures/md/piap120.toml"
