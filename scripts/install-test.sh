#!/usr/bin/env bash
# Installs abut into a temporary prefix, then configures, builds and runs the
# out-of-tree model script examples/install_test against it with find_package(abut)
# (the model and its element's contract test); then the same against the build
# tree (abut_DIR = the build directory).
set -euo pipefail
build=${1:-build}
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

# build_and_run NAME CMAKE_ARGS...: configure, build and run the example.
build_and_run() {
  local name=$1
  shift
  cmake -S examples/install_test -B "$work/$name" -DCMAKE_BUILD_TYPE=Release "$@" > "$work/$name.configure.log" 2>&1 \
    || { cat "$work/$name.configure.log"; exit 1; }
  cmake --build "$work/$name" -j "$(nproc)" > "$work/$name.build.log" 2>&1 || { cat "$work/$name.build.log"; exit 1; }
  "$work/$name/my_model"
  "$work/$name/storey_shear_spring_test" --gtest_brief=1
}
build_and_run installed -DCMAKE_PREFIX_PATH="$prefix"
echo "install-test: the out-of-tree model script and its contract test built and ran against the installed abut"
build_and_run build-tree -Dabut_DIR="$(cd "$build" && pwd)"
echo "install-test: the same against the build tree ($build)"
