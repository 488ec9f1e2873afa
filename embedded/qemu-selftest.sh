#!/usr/bin/env bash
# Builds the Cortex-M4F self-test and runs it under qemu-system-arm
# (mps2-an386, semihosting). Exits non-zero on any failure. Installs the
# target and qemu if missing (Debian).
set -euo pipefail
cd "$(dirname "$0")"
rustup target add thumbv7em-none-eabihf >/dev/null
if ! command -v qemu-system-arm >/dev/null; then
  apt-get update -qq && apt-get install -y -qq qemu-system-arm >/dev/null
fi
cargo build --release --bin projcap-selftest --features micromath
rc=0
out="$(timeout 300 cargo run --release --bin projcap-selftest --features micromath 2>/dev/null)" || rc=$?
if [ "$rc" -ne 0 ]; then echo "$out"; echo "selftest FAILED (qemu exit $rc)"; exit 1; fi
echo "$out"
echo "$out" | grep -q ' 0 failures$' || { echo "selftest FAILED"; exit 1; }
