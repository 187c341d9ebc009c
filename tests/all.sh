#!/usr/bin/env bash
# The test command of README.md: unit + integration + router tests, then
# the service-level curl tests against the real server on loopback.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release
bash tests/service.sh
