#!/usr/bin/env bash
# Builds the libFuzzer targets (tools/fuzz: one per format we read) with clang, ASan and UBSan,
# and runs each for a bounded time: SECONDS_PER_TARGET (default 25 s; 9 targets stay under the
# 5 minute CI budget). Each starts from its corpus in tools/fuzz/corpus/<format>/. A crash leaves
# its input in build-fuzz/crashes/<format>/ and fails the job; copy it into the corpus (the
# normal test run replays the corpora) when it is fixed.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
seconds=${1:-25}
dir=${BUILD_DIR:-build-fuzz}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  "-DAUGPLAN_FAMILIES=core;sim;maps;datasets;complete" -DAUGPLAN_BUILD_TESTS=OFF -DAUGPLAN_BUILD_BENCH=OFF \
  -DAUGPLAN_FUZZ=ON
formats=(pipeline recording layout mesh apmap dataset_text image model_card sweep)
cmake --build "$dir" --target "${formats[@]/#/fuzz_}" -j "$(nproc)"
failed=()
for f in "${formats[@]}"; do
  mkdir -p "$dir/corpus/$f" "$dir/crashes/$f"
  # The repository's corpus is read-only input; new inputs go to the build folder's copy.
  echo "== fuzz_$f: ${seconds} s"
  if ! "$dir/bin/fuzz_$f" "$dir/corpus/$f" "tools/fuzz/corpus/$f" -max_total_time="$seconds" -max_len=4096 \
      -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -artifact_prefix="$dir/crashes/$f/" \
      -print_final_stats=1 -seed=1 2>&1 | tail -n 25; then
    failed+=("$f")
  fi
done
if ((${#failed[@]})); then
  echo "fuzzing found inputs that crash or hang: ${failed[*]} (inputs in $dir/crashes/)" >&2
  exit 1
fi
echo "fuzzing: no findings in ${#formats[@]} targets x ${seconds} s"
