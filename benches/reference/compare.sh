#!/usr/bin/env bash
# nullpath vs the NumPy reference on the study, in one go on this machine:
# 1. checks that both compute the same trajectory (q after STEPS steps),
# 2. times both and prints the ratio.
# Usage: bash benches/reference/compare.sh [STEPS]   (default 1000, a multiple of 10)
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-1000}
cargo build --release --quiet --bin nullpath
bin=target/release/nullpath
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The study shortened to `steps` steps (samples every 10 ms include the last).
python3 - "$steps" "$tmp/study.json" <<'PY'
import json, sys
spec = json.load(open("assets/scenarios/study.json"))
spec["timing"]["duration"] = int(sys.argv[1]) * spec["control"]["dt"]
json.dump(spec, open(sys.argv[2], "w"))
PY
"$bin" run --json "$tmp/study.json" > "$tmp/run.json"

# NumPy timing with the machine's OpenBLAS overrides unset (this command only).
ref=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE \
    python3 benches/reference/nullpath_ref.py --steps "$steps" --check "$tmp/run.json")
echo "$ref"
bench=$("$bin" bench --steps 80000)
echo "$bench"

ref_us=$(sed -n 's/^numpy reference: \([0-9.]*\) us.*/\1/p' <<<"$ref")
rust_us=$(sed -n 's/^ *analytic gradient: *\([0-9.]*\) us.*/\1/p' <<<"$bench")
python3 -c "import sys; r, n = float(sys.argv[1]), float(sys.argv[2]); print(f'ratio: nullpath {n:.3f} us/step vs NumPy {r:.1f} us/step = {r / n:.0f}x faster')" "$ref_us" "$rust_us"
