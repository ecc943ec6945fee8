#!/usr/bin/env bash
# Installs what the tests need, builds with warnings as errors, and runs the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
RRR_CMAKE_ARGS="-DRRR_WERROR=ON" ./scripts/setup.sh --test
ctest --test-dir build --output-on-failure -j "$(nproc)"
