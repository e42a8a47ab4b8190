#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite through ctest.
# Fails (non-zero) when any test fails.
#   ./tools/test.sh              Release build in build/
#   ./tools/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
preset=default
dir=build
exclude='^$'
if [ "${1:-}" = "--sanitize" ]; then
  preset=asan
  dir=build-asan
  # Any report fails the run; Mesa's own process-lifetime allocations are
  # suppressed (tests/sanitizer/lsan.supp), nothing of ours.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$BROWNOUT_ROOT/tests/sanitizer/lsan.supp:print_suppressions=0"
  # The long wake validations (convergence studies, 60 s hovers, the
  # ground-effect power curves) run in the Release suite only: under the
  # sanitizers they take ten times as long to run code the shorter wake
  # tests (the approach to landing, the outwash laws at one radius, the
  # dust and render tests) already exercise under them.
  exclude='^(Outwash\.(DefaultsAreConvergedAtOneRadius|WakeAgeIsConvergedAtTwoRadii|InducedPowerInGroundEffectBetweenCheesemanBennettAndHayden|DecaysAndThickensLikeAWallJetBell407)|FreeWakeStability\.SixtySecondsHover.*|FreeWake\.InflowFallsInGroundEffectLikeCheesemanBennett)$'
fi
brownout_build "$preset"
# llvmpipe's rasteriser threads: output is identical for any count.
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
ctest --test-dir "$dir" --output-on-failure --parallel "$(nproc)" --exclude-regex "$exclude"
