#!/usr/bin/env bash
# The installed package as an outsider uses it.
# usage: run-consumer-test.sh static <build dir> <tests/install> <scratch> <cxx flags> <cxx> <version>
#        run-consumer-test.sh shared <source dir> <tests/install> <scratch> <cxx flags> <cxx> <version>
#  static: installs <build dir>; checks no debug info, the CMake package (all,
#          `COMPONENTS tracking` finding no GLFW/ImGui/cairo/epoxy, an unknown
#          component's message), pkg-config --static, the installed thirdeye
#          finding share/thirdeye/configs.
#  shared: builds the libraries with BUILD_SHARED_LIBS=ON (no apps, no tests),
#          installs them, links the tracking consumer by CMake and by pkg-config.
set -euo pipefail
mode=$1 tree=$2 src=$3 work=$4 flags=$5 cxx=$6 version=$7
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
fail() { echo "FAIL: $*"; exit 1; }

consumer() { # <name> <source> [cmake args...]
  local name=$1 dir=$2
  shift 2
  cmake -S "$dir" -B "$work/$name" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags -DEXPECTED_VERSION=\\\"$version\\\"" \
        -DCMAKE_BUILD_TYPE=Release "$@" >"$work/$name.configure.log" 2>&1 \
    || { cat "$work/$name.configure.log"; fail "$name: configure"; }
  cmake --build "$work/$name" >"$work/$name.build.log" 2>&1 \
    || { cat "$work/$name.build.log"; fail "$name: build"; }
}

if [ "$mode" = shared ]; then
  cmake -S "$tree" -B "$work/lib" -G Ninja -DBUILD_SHARED_LIBS=ON -DTHIRDEYE_BUILD_APPS=OFF \
        -DTHIRDEYE_BUILD_TESTS=OFF -DTHIRDEYE_BUILD_BENCHMARKS=OFF -DTHIRDEYE_PYTHON=OFF \
        -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" >"$work/lib.configure.log" 2>&1 \
    || { cat "$work/lib.configure.log"; fail "shared: configure"; }
  cmake --build "$work/lib" >"$work/lib.build.log" 2>&1 || { tail -50 "$work/lib.build.log"; fail "shared: build"; }
  cmake --install "$work/lib" --prefix "$prefix" >"$work/install.log"
  test -f "$prefix/lib/libthirdeye_tracking.so" || fail "no libthirdeye_tracking.so installed"
  consumer tracking "$src/consumer-tracking"
  "$work/tracking/tracking-consumer"
  # Captured first: under pipefail, `ldd | grep -q` fails whenever grep exits
  # before ldd has written its last line (SIGPIPE), which is a matter of timing.
  libs=$(ldd "$work/tracking/tracking-consumer")
  [[ "$libs" == *"$prefix/lib/libthirdeye_tracking.so"* ]] \
    || { echo "$libs"; fail "the consumer does not use the installed shared library"; }
  export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
  test "$(pkg-config --modversion thirdeye)" = "$version" || fail "pkg-config --modversion"
  # shellcheck disable=SC2046 # the flags are words
  "$cxx" $flags "$src/consumer-tracking/main.cpp" -o "$work/pc-tracking" \
    $(pkg-config --cflags --libs thirdeye) -Wl,-rpath,"$prefix/lib" || fail "pkg-config build"
  "$work/pc-tracking"
  echo "shared libraries and pkg-config: ok"
  exit 0
fi

cmake --install "$tree" --prefix "$prefix" >"$work/install.log"
test -f "$prefix/lib/cmake/ThirdEye/ThirdEyeConfig.cmake" || fail "no ThirdEyeConfig.cmake installed"
test -f "$prefix/include/thirdeye/config/ParameterList.hpp" || fail "headers not installed"
test -f "$prefix/include/thirdeye/core/Version.hpp" || fail "Version.hpp not installed"
for f in "$prefix"/lib/libthirdeye_*.a "$prefix/bin/thirdeye"; do
  sections=$(readelf -S "$f")
  if [[ "$sections" == *".debug_info"* ]]; then fail "$f carries debug info"; fi
done
test -f "$prefix/share/thirdeye/configs/shadow.plf" || fail "configs not installed"
test -f "$prefix/share/thirdeye/demos/shadow/shadow.cpp" || fail "demo sources not installed"

# The whole package, with no CMAKE_CXX_STANDARD in the consumer.
consumer all "$src/consumer"
"$work/all/consumer"

# Only tracking: GLFW cannot be found, and nothing that draws is looked for.
consumer tracking "$src/consumer-tracking" -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON
"$work/tracking/tracking-consumer"
if grep -E '^(glfw3_DIR|__pkg_config_checked_(imgui|cairo|epoxy|egl)|tinyobjloader_DIR)' \
     "$work/tracking/CMakeCache.txt"; then
  fail "COMPONENTS tracking looked for a dependency it does not need"
fi
# The libraries it names itself (readelf), not what OpenCV's own libraries
# pull in (ldd lists those too: videoio -> GStreamer -> cairo).
if readelf -d "$work/tracking/tracking-consumer" | grep NEEDED | grep -E 'glfw|imgui|cairo|epoxy'; then
  fail "the tracking consumer links a library it does not need"
fi

# An unknown component is named, with the known ones.
mkdir -p "$work/unknown"
printf 'cmake_minimum_required(VERSION 3.25)\nproject(U LANGUAGES CXX)\nfind_package(ThirdEye REQUIRED COMPONENTS trackin)\n' \
  >"$work/unknown/CMakeLists.txt"
if cmake -S "$work/unknown" -B "$work/unknown/build" -DCMAKE_PREFIX_PATH="$prefix" >"$work/unknown.log" 2>&1; then
  fail "an unknown component was accepted"
fi
grep -q "ThirdEye has no component 'trackin'; its components: app, calib" "$work/unknown.log" \
  || { cat "$work/unknown.log"; fail "unknown component message"; }

# pkg-config, static: every library and what they link.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
test "$(pkg-config --modversion thirdeye)" = "$version" || fail "pkg-config --modversion"
# shellcheck disable=SC2046
"$cxx" $flags "$src/consumer-tracking/main.cpp" -o "$work/pc-tracking" \
  $(pkg-config --static --cflags --libs thirdeye) || fail "pkg-config --static build"
"$work/pc-tracking"

# The installed program finds its demos' configurations by name.
(cd "$work" && "$prefix/bin/thirdeye" config check shadow >"$work/check.log") \
  || { cat "$work/check.log"; fail "installed thirdeye config check shadow"; }
grep -q "# Valid for demo 'shadow': $prefix/share/thirdeye/configs/shadow.plf" "$work/check.log" \
  || { head -3 "$work/check.log"; fail "installed thirdeye did not use share/thirdeye/configs"; }
echo "static install, components, pkg-config, share/thirdeye: ok"
