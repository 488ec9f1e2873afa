#!/usr/bin/env bash
# Instruction counts of the samplers on the emulated Cortex-M4F, relative to
# cone sampling in the same run: qemu-system-arm with -icount shift=0 (one
# virtual nanosecond per guest instruction), SysTick as the counter; f32
# (libm) and FastF32 (feature micromath). See src/bin/icount.rs.
set -euo pipefail
cd "$(dirname "$0")"
rustup target add thumbv7em-none-eabihf >/dev/null
if ! command -v qemu-system-arm >/dev/null; then
  apt-get update -qq && apt-get install -y -qq qemu-system-arm >/dev/null
fi
# The two maps, then AutoMap in a build of its own (see src/bin/icount.rs).
for features in micromath micromath,auto; do
  cargo build -q --release --bin icount --features "$features"
  timeout 300 qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic -icount shift=0 \
    -semihosting-config enable=on,target=native -kernel target/thumbv7em-none-eabihf/release/icount
done
