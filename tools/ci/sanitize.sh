#!/usr/bin/env bash
# Builds the framework and the plugin families that read files or take coordinates from outside
# (sim, maps, datasets, complete and the stages between them), their tests, the sweep tools and
# the fuzz-corpus replays with AddressSanitizer and UndefinedBehaviorSanitizer, and runs them.
# The heavy planning/mapping families that read nothing from outside (OMPL, OctoMap, PCL) stay
# out to keep CI within its hour; their inputs arrive through the readers checked here.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
dir=${BUILD_DIR:-build-asan}
families="core;sim;eval_planning;maps;datasets;complete;eval_depth;sparsify;motion"
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DAUGPLAN_CORE_ONLY=OFF "-DAUGPLAN_FAMILIES=$families" \
  -DAUGPLAN_BUILD_BENCH=OFF -DAUGPLAN_SANITIZE=address,undefined
cmake --build "$dir" -j "$(nproc)"
labels="^(${families//;/|}|sweep|fuzz)$"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$dir" -L "$labels" --output-on-failure -j "$(nproc)"
