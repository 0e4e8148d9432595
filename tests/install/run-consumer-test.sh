#!/usr/bin/env bash
# usage: run-consumer-test.sh <thirdeye build dir> <consumer source> <scratch dir> <cxx flags> <cxx>
set -euo pipefail
build=$1 src=$2 work=$3 flags=$4 cxx=$5
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/lib/cmake/ThirdEye/ThirdEyeConfig.cmake" || { echo "no ThirdEyeConfig.cmake installed"; exit 1; }
test -f "$work/prefix/include/thirdeye/config/ParameterList.hpp" || { echo "headers not installed"; exit 1; }
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/build/consumer"
