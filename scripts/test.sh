#!/usr/bin/env bash
# Runs the whole test suite of an existing build (scripts/setup.sh makes one).
set -euo pipefail
cd "$(dirname "$0")/.."
exec ctest --test-dir build --output-on-failure --parallel "$(nproc 2>/dev/null || echo 2)" "$@"
