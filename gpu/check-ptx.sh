#!/usr/bin/env bash
# Builds the CUDA kernels to PTX with the toolchain pinned in
# rust-toolchain.toml (rustup installs it, with rust-src, on first use) and
# checks what matters on a GPU: each kernel entry is there; no call the
# target cannot resolve (no .extern, every called function defined in the
# module); no f64 instruction in the f32 module; per-thread local memory
# within a stated bound. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")"
toolchain="$(sed -n 's/^channel = "\(.*\)"/\1/p' rust-toolchain.toml)"
rustup toolchain list | grep -q "^$toolchain" ||
  rustup toolchain install "$toolchain" --profile minimal --component rust-src
cargo --version
mkdir -p target/ptx
for prec in f32 f64; do
  # One target directory a precision, and the .s removed first, so that the
  # copied PTX is this build's (cargo keeps an up-to-date one otherwise).
  rm -f target/$prec/nvptx64-nvidia-cuda/release/deps/projcap_gpu-*.s
  touch src/lib.rs
  cargo rustc --release --target-dir "target/$prec" --no-default-features --features "$prec" -- --emit=asm
  cp target/$prec/nvptx64-nvidia-cuda/release/deps/projcap_gpu-*.s "target/ptx/projcap_$prec.ptx"
done
python3 - <<'PY'
import re, sys
# Local memory per thread (the largest stack frame of a function: the
# set-up's arrays, the 12-node batch and the tip chart's knots), bytes.
LOCAL_BOUND = {"f32": 1024, "f64": 2048}
ENTRIES = {"f32": ["projcap_parallel_f32", "projcap_radial_f32", "projcap_radial_single_f32", "projcap_auto_f32"], "f64": ["projcap_parallel_f64"]}
bad = 0
for prec in ("f32", "f64"):
    text = open(f"target/ptx/projcap_{prec}.ptx").read()
    entries = re.findall(r"^\.visible \.entry (\w+)\(", text, re.M)
    defined = set(re.findall(r"^(?:\.visible )?\.func\s+(?:\([^)]*\)\s*)?(\w+)\s*\(\s*$", text, re.M))
    defined |= set(re.findall(r"^(?:\.visible )?\.func\s+(?:\([^)]*\)\s*)?(\w+)\($", text, re.M))
    called = set(re.findall(r"call(?:\.uni)?\s+(?:\([^)]*\),\s*)?(\w+),", text))
    externs = re.findall(r"^\.extern .*$", text, re.M)
    f64 = [l for l in text.splitlines() if re.match(r"^\s+[a-z][\w.]*\.f64\b", l)]
    depots = [int(n) for n in re.findall(r"__local_depot\d+\[(\d+)\]", text)]
    problems = []
    for e in ENTRIES[prec]:
        if e not in entries:
            problems.append(f"kernel {e} missing")
    if externs:
        problems.append(f"{len(externs)} .extern declarations: {externs[:3]}")
    unresolved = sorted(called - defined)
    if unresolved:
        problems.append(f"calls to functions not in the module: {unresolved[:3]}")
    if prec == "f32" and f64:
        problems.append(f"{len(f64)} f64 instructions in the f32 module, e.g. {f64[0].strip()}")
    local = max(depots, default=0)
    if local > LOCAL_BOUND[prec]:
        problems.append(f"local memory {local} bytes > {LOCAL_BOUND[prec]}")
    print(f"ptx {prec}: entries {entries}, {len(called)} called functions all defined, "
          f"{len(f64)} f64 instructions, largest local frame {local} bytes "
          f"(bound {LOCAL_BOUND[prec]}), {len(text.splitlines())} lines")
    for p in problems:
        print(f"  FAIL: {p}")
    bad += len(problems)
print(f"{0 if bad else 2} passed, {bad} failed")
sys.exit(1 if bad else 0)
PY
