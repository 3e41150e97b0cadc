#!/usr/bin/env bash
# ctest registers each Catch2 test case by name (catch_discover_tests), and CMake splits names at
# ';': a test case whose name holds one is registered under fragments that match nothing and then
# "passes" without running. Refuse such names.
#   bash tests/support/check_test_names.sh TESTS_DIR
set -euo pipefail
if bad=$(grep -rnE 'TEST_CASE\("[^"]*;' "$1" --include='*.cpp'); then
  echo "test case names must not contain ';' (ctest would skip them):" >&2
  echo "$bad" >&2
  exit 1
fi
echo "test case names: ok"
