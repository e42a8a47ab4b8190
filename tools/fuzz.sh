#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for a
# bounded time from a seed corpus of the project's own scenes and CSVs.
# Fails on any crash, leak or timeout (libFuzzer exits non-zero).
#   ./tools/fuzz.sh            60 s a target (CI)
#   ./tools/fuzz.sh 3600       an hour a target, by hand
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
seconds="${1:-60}"
brownout_build fuzz
export LSAN_OPTIONS="suppressions=$BROWNOUT_ROOT/tests/sanitizer/lsan.supp"
work="build-fuzz/corpus"
rm -rf "$work"
mkdir -p "$work"/{scene,yaml,cluster_csv,trajectory_csv,wind_table}
cp scenes/*.yaml scenes/probe/*.yaml tests/golden/*.yaml tests/data/*.yaml "$work/scene/"
# Regular files only: the corpus holds symbolic-link loops on purpose.
find tests/bad_inputs -maxdepth 1 -type f -name '*.yaml' -exec cp {} "$work/scene/" \;
cp "$work"/scene/*.yaml assets/aircraft/*.yaml "$work/yaml/"
cp scenes/data/*.csv tests/data/two_clusters.csv tests/bad_inputs/csv_*.csv "$work/cluster_csv/"
cp tests/bad_inputs/traj_*.csv "$work/trajectory_csv/"
printf 't,x,y,z\n0,0,0,30\n20,0,0,0\n' > "$work/trajectory_csv/descent.csv"
printf 't,x,y,z,heading_deg,pitch_deg,roll_deg\n0,0,-150,40,0,5,0\n12,0,-40,15,0,8,0\n24,0,0,0,0,3,0\n' > "$work/trajectory_csv/approach.csv"
cp tests/bad_inputs/wind_*.csv "$work/wind_table/"
printf 'x,y,z,u,v,w\n0,0,0,1,0,0\n10,0,0,1,0,0\n0,10,0,1,0,0\n10,10,0,1,0,0\n' > "$work/wind_table/grid.csv"
# -timeout is the hang detector: the slowest seeds (scenes that load the
# 4 MB mixed-landing-zone mesh) take 3-4 s under ASan + coverage here, and
# libFuzzer runs a unit twice when it checks it for leaks.
for target in scene yaml cluster_csv trajectory_csv wind_table; do
  echo "fuzz: $target for $seconds s"
  "./build-fuzz/fuzz_$target" "$work/$target" -max_total_time="$seconds" -timeout=30 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix=build-fuzz/ 2>&1 | tail -n 12
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "fuzz: $target failed"; exit 1; }
done
