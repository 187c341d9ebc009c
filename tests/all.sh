#!/usr/bin/env bash
# The test command of README.md: unit + integration + router tests, then
# the service-level curl tests against the real server on loopback, then
# the hostile-input regression tests (their own servers).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release
bash tests/service.sh
bash tests/hostile.sh
