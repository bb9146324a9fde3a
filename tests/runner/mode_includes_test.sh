#!/bin/sh
# Only runner/mode_dispatch.cpp chooses between the two modes (issue #14): every other file
# of runner/ includes gridworld headers or car-following headers, never both, so a mode's
# code can be read, changed and tested without the other's.
#   gridworld:      runner/gridworld_*  sim/gridworld/*  config/gridworld_*
#   car-following:  runner/following_*  runner/sweep_following*  sim/car/*  config/following_*
# config/scenario.h (the variant of both scenario kinds) counts as neither: it names a mode,
# it runs none.
# usage: mode_includes_test.sh SOURCE_DIR
set -eu
src=$1
dispatch=runner/mode_dispatch.cpp
cd "$src"
[ -f "$dispatch" ] || { echo "FAIL: $dispatch is missing"; exit 1; }
status=0
for file in runner/*.h runner/*.cpp; do
  [ "$file" = "$dispatch" ] && continue
  if grep -Eq '^[[:space:]]*#[[:space:]]*include[[:space:]]*"(runner/gridworld_|sim/gridworld/|config/gridworld_)' "$file" &&
     grep -Eq '^[[:space:]]*#[[:space:]]*include[[:space:]]*"(runner/following_|runner/sweep_following|sim/car/|config/following_)' "$file"; then
    echo "FAIL: $file includes both gridworld and car-following headers; let $dispatch choose"
    status=1
  fi
done
[ $status -eq 0 ] && echo "ok: only $dispatch includes both modes"
exit $status
