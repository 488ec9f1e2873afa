#!/usr/bin/env bash
# .text bytes that each sampler adds to a Cortex-M4F firmware (thumbv7em,
# LTO, panic = abort), at opt-level "s" and "3", measured against a baseline
# that links none. Needs arm-none-eabi-size (Debian binutils-arm-none-eabi).
set -euo pipefail
cd "$(dirname "$0")"
command -v arm-none-eabi-size >/dev/null || { apt-get update -qq && apt-get install -y -qq binutils-arm-none-eabi >/dev/null; }
text() {
  CARGO_PROFILE_RELEASE_OPT_LEVEL="$1" cargo build -q --release --bin size_probe --no-default-features ${2:+--features "$2"}
  arm-none-eabi-size -A target/thumbv7em-none-eabihf/release/size_probe | awk '$1 == ".text" { print $2 }'
}
printf '| linked | opt-level "s" | opt-level "3" |\n|---|---|---|\n'
base_s=$(text s ""); base_3=$(text 3 "")
printf '| baseline (runtime only) | %s | %s |\n' "$base_s" "$base_3"
for f in cone parallel radial auto "cone,parallel,radial"; do
  s=$(text s "$f"); t=$(text 3 "$f")
  printf '| + %s | +%s | +%s |\n' "$f" $((s - base_s)) $((t - base_3))
done
