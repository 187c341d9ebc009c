#!/usr/bin/env bash
# Fuzz smoke run (the last step of .ci/run): installs cargo-fuzz when it is
# missing (`cargo install cargo-fuzz --locked`, about 1.5 min), builds the
# `plan`, `shapes` and `documents` targets (a sanitizer build of the crate: several
# minutes the first time) and fuzzes each for SECONDS (default 25) starting
# from its committed corpus. New inputs go to a temporary directory, so
# fuzz/corpus/* stays as committed; a crash is saved under
# fuzz/artifacts/<target>/ and fails the run.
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

passed=0
for target in plan shapes documents; do
    cargo fuzz build "$target"
    out="$tmp/$target"
    mkdir -p "$out"
    dict=()
    if [ -f "fuzz/$target.dict" ]; then
        dict=(-dict="fuzz/$target.dict")
    fi
    if ! cargo fuzz run "$target" "$out" "fuzz/corpus/$target" -- -max_total_time="$seconds" \
        -max_len=4096 -timeout=20 "${dict[@]}" -print_final_stats=1 >"$tmp/$target.log" 2>&1; then
        tail -n 40 "$tmp/$target.log"
        echo "fuzz: $passed passed, 1 failed ($target)"
        exit 1
    fi
    runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$tmp/$target.log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz smoke: $runs executions of the $target target in ${seconds} s, no crash ($(ls "$out" | wc -l) new inputs)"
    passed=$((passed + 1))
done
echo "fuzz: $passed passed, 0 failed"
