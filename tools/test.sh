#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite through ctest.
# Fails (non-zero) when any test fails.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
brownout_build default
# llvmpipe's rasteriser threads: output is identical for any count.
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
