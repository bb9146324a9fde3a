#!/usr/bin/env bash
# Quick start: install what is missing, build satsim (Release), run the default scenario
# (car-following: train the haptic pedal, test it, write the summary, logs and pictures).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSATSIM_BUILD_BENCH=OFF >/dev/null
cmake --build build -j"$(nproc)" --target satsim
build/app/satsim run scenarios/following/default.toml  # into out/following/default/
