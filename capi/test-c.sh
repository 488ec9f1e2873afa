#!/usr/bin/env bash
# Builds the static library, compiles the C test against the header with
# the system C compiler (warnings are errors), and runs it on the committed
# truth table. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cc >/dev/null || { apt-get update -qq && apt-get install -y -qq gcc libc6-dev >/dev/null; }
cargo build -q --release -p projcap-capi
out=target/capi
mkdir -p "$out"
cc -std=c11 -O2 -Wall -Wextra -Werror -pedantic -I capi/include \
  capi/tests/truth.c target/release/libprojcap_capi.a -lm -lpthread -ldl -o "$out/truth"
# C++ sees the same header (extern "C", no C-only constructs).
if command -v c++ >/dev/null; then
  printf '#include "projcap.h"\nint main() { projcap_cap_f c; return projcap_cap_from_angles_f(0.3f, 0.1f, &c); }\n' > "$out/cxx.cpp"
  c++ -std=c++11 -Wall -Wextra -Werror -I capi/include "$out/cxx.cpp" target/release/libprojcap_capi.a -lpthread -ldl -o "$out/cxx"
  "$out/cxx"
fi
"$out/truth" tests/data/sample_truth.csv
