#!/usr/bin/env bash
# Runs every reader's fuzz target for SECONDS each, one after another (one
# process at a time: fuzzing takes a core), and prints how many inputs each ran.
# usage: tests/fuzz/run.sh SECONDS [BUILD_DIR]   (BUILD_DIR defaults to build-fuzz)
# The build is configured with clang-14 and PLATEFIT_FUZZ=ON when it is not yet;
# `bash third_party/setup.sh --fuzz` installs clang. A crash stops the run with
# its reproducer saved in BUILD_DIR/tests/fuzz/crashes/.
set -euo pipefail
seconds="${1:?usage: tests/fuzz/run.sh SECONDS [BUILD_DIR]}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${2:-$root/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPLATEFIT_FUZZ=ON
fi
cmake --build "$build" -j2 --target platefit_fuzz_targets
readers=(stl_binary stl_ascii obj plan nrrd nifti metaimage inr catalog)
crashes="$build/tests/fuzz/crashes"
mkdir -p "$crashes"
summary=()
for reader in "${readers[@]}"; do
  work="$build/tests/fuzz/corpus/$reader"
  log="$build/tests/fuzz/$reader.log"
  mkdir -p "$work"
  echo "fuzzing $reader for $seconds s"
  if ! "$build/platefit_fuzz_$reader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$crashes/$reader-" "$work" "$root/tests/fuzz/corpus/$reader" \
       >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz_$reader FAILED: see $log and $crashes" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  summary+=("$(printf '%-11s %12s executions in %s s, no crash' "$reader" "${runs:-?}" "$seconds")")
done
printf '%s\n' "${summary[@]}"
