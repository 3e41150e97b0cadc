#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: every plugin family,
# every test (unit tests, pipeline and study scripts, the malformed-input campaign, the fuzz
# corpus replays), in a Debug build (assertions on) compiled at -O1, the optimisation level ASan
# is designed for (at -O0 the closed-loop flights ran 10x slower than in Release and the suite
# did not fit CI's hour), with line tables only (-g1: file:line in every report, a ninth of the
# disk of -g). Only the out-of-tree SDK test is left out (it builds against an install
# of this tree, which would need the sanitizer runtime in the plugin's link too).
#   tools/ci/sanitize.sh [ctest arguments...]     e.g. -L maps, or -R test_explore
set -euo pipefail
cd "$(dirname "$0")/../.."
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
dir=${BUILD_DIR:-build-asan}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" "-DCMAKE_C_FLAGS_DEBUG=-O1 -g1" \
  -DAUGPLAN_CORE_ONLY=OFF -DAUGPLAN_FAMILIES= -DAUGPLAN_BUILD_BENCH=OFF -DAUGPLAN_SANITIZE=address,undefined
cmake --build "$dir" -j "$(nproc)"
# intercept_tls_get_addr=0: up to GCC 13 the runtime's __tls_get_addr interceptor takes a dynamic TLS
# block for one with a pre-2.25 glibc header whenever its address happens to sit at that header's
# size past a page boundary, reads a bogus range from it and the leak checker's tracer dies at exit
# ("Tracer caught signal 11", google/sanitizers#1322): a failure that depends on where malloc put
# a plugin's TLS, i.e. a flake. Without the interceptor the dynamic TLS of the dlopen'ed plugins
# is not scanned as a root: heap memory reachable only from a thread_local (maps' ESDF scratch)
# must be freed by its destructor when its thread ends - the main thread's run at exit, before
# the leak check - or it is reported, which is what we want.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" "$@"
