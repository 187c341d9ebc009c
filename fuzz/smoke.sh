#!/usr/bin/env bash
# Fuzz smoke run (the last step of .ci/run): installs cargo-fuzz when it is
# missing (`cargo install cargo-fuzz --locked`, about 1.5 min), builds the
# `plan` target (a sanitizer build of the crate: several minutes the first
# time) and fuzzes it for SECONDS (default 25) starting from the committed
# corpus. New inputs go to a temporary directory, so fuzz/corpus/plan stays
# as committed; a crash is saved under fuzz/artifacts/plan/ and fails the run.
#
#   bash fuzz/smoke.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-25}
if ! cargo fuzz --version >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# cargo-fuzz passes nightly-only flags (-Zsanitizer=address); RUSTC_BOOTSTRAP
# lets the stable toolchain accept them.
export RUSTC_BOOTSTRAP=1
cargo fuzz build plan
if ! cargo fuzz run plan "$tmp" fuzz/corpus/plan -- -max_total_time="$seconds" \
    -max_len=4096 -timeout=20 -dict=fuzz/plan.dict -print_final_stats=1 >"$tmp/fuzz.log" 2>&1; then
    tail -n 40 "$tmp/fuzz.log"
    echo "fuzz: 0 passed, 1 failed"
    exit 1
fi
runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$tmp/fuzz.log" | grep -o '[0-9]*$' || echo "?")
echo "fuzz smoke: $runs executions of the plan target in ${seconds} s, no crash ($(ls "$tmp" | grep -vc fuzz.log) new inputs)"
echo "fuzz: 1 passed, 0 failed"
