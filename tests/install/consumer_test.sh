#!/bin/sh
# Installs the build tree into a fresh prefix and builds and runs tests/install/consumer against it:
# find_package(satsim) with imported targets, public headers, the installed data dir, the tool.
# usage: consumer_test.sh BUILD_DIR WORK_DIR [CMAKE_GENERATOR]
set -eu
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$here/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
# The installed tool finds its shipped sweep files beside itself, not in the source tree.
cd "$work"
"$work/prefix/bin/satsim" bench paper --learners 2 --epochs 100 --sections 4.2 --emit parallel --out "$work/emit" >/dev/null
test -f "$work/prefix/share/satsim/scenarios/sweeps/bench_paper_4_2.toml"
test -f "$work/prefix/lib/python3/dist-packages/satsim/__init__.py" || test ! -d "$build/python"
echo "consumer ok"
