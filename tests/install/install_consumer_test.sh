#!/usr/bin/env bash
# Installs the build into a temporary prefix and checks the package from outside
# the source and build trees: the installed fpx finds its built-in environments
# in <prefix>/share/fpx/assets without FPX_ASSETS_DIR, and examples/consumer
# builds against it with find_package(fpx) and routes the installed maze plan.
# With PYTHON (the interpreter the module was built for), the installed Python
# module is imported from <prefix>/lib/python3/dist-packages and finds the same
# assets (the maze environment) without FPX_ASSETS_DIR.
# usage: install_consumer_test.sh BUILD_DIR SOURCE_DIR CXX CC [FLAGS [PYTHON]]
# FLAGS are the sanitizer flags of an instrumented build (its static libraries
# need them at the consumer's link too).
set -euo pipefail
build=$1 src=$2 cxx=$3 cc=$4 flags=${5:-} python=${6:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
unset FPX_ASSETS_DIR

step() {  # step NAME COMMAND...: runs it quietly, prints its output when it fails
  local name=$1
  shift
  "$@" > "$tmp/$name.log" 2>&1 || { echo "install test: $name failed:"; cat "$tmp/$name.log"; exit 1; }
}

step install cmake --install "$build" --prefix "$tmp/prefix"
for f in bin/fpx lib/cmake/fpx/fpxConfig.cmake lib/cmake/fpx/fpxTargets.cmake \
         include/fpx/floorplan/import.hpp share/fpx/assets/environments/maze.yaml; do
  [ -e "$tmp/prefix/$f" ] || { echo "install test: $f not installed"; exit 1; }
done
step mesh "$tmp/prefix/bin/fpx" mesh maze -o "$tmp/maze.obj"
[ -s "$tmp/maze.obj" ] || { echo "install test: fpx mesh maze wrote nothing"; exit 1; }

step configure cmake -S "$src/examples/consumer" -B "$tmp/consumer" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags"
step build cmake --build "$tmp/consumer"
out=$("$tmp/consumer/plan_route" "$tmp/prefix/share/fpx/assets/plans/maze.dxf")
echo "$out"
[[ "$out" == "free area "*" m^2, route "*" m through "*" viewpoints" ]]

if [ -n "$python" ]; then
  module_dir="$tmp/prefix/lib/python3/dist-packages"
  ls "$module_dir"/fpx*.so > /dev/null 2>&1 || { echo "install test: the Python module is not installed"; exit 1; }
  step python env PYTHONPATH="$module_dir" "$python" -c '
import fpx, sys
assert fpx.__file__.startswith(sys.argv[1]), fpx.__file__
run = fpx.explore("maze", planner="rcp", duration_s=5.0)
assert run["summary"]["environment"] == "maze"
print("python module ok:", fpx.__file__)' "$module_dir"
  cat "$tmp/python.log"
fi
