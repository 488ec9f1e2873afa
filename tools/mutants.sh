#!/usr/bin/env bash
# Mutation testing of the core crate (cargo-mutants), sized for a 2-core
# machine: the `mutants` profile (the test profile without debug info),
# two jobs, the optional features on (heapless, micromath, mint), doctests skipped (each is its own binary; they document, the
# tests under tests/ and src/ judge), no shuffle.
#
#   bash tools/mutants.sh [--file src/PATH.rs]... [--shard k/n]
#       run the mutants of those files (all of src/ without --file), then
#       fold the outcomes into docs/mutants.md (per-file counts at this
#       commit; the missed mutants listed by name);
#   bash tools/mutants.sh --std
#       the `std` feature's backend (src/scalar/std_backend.rs), which the
#       other runs do not build: its mutants with `--features std`;
#   bash tools/mutants.sh --in-diff REV [--max N]
#       only the mutants on lines changed since REV (CI); at most N of them
#       (default 40, one round-robin shard beyond that); exits non-zero
#       if one is missed that docs/mutants.md does not justify.
#
# About 10 s a mutant on one job here (5-6 s build, 4 s tests), so about
# 5 s with two; the whole crate (about 3 700 mutants) takes about 5 hours:
# run it a few files, or a shard, at a time.
set -euo pipefail
cd "$(dirname "$0")/.."

version=27.1.0
install() {
    if ! cargo mutants --version 2>/dev/null | grep -q "$version"; then
        cargo install cargo-mutants --locked --version "$version"
    fi
}

std_backend=src/scalar/std_backend.rs
common=(-p projcap --features heapless,micromath,mint --profile mutants -j 2 --no-shuffle --output target/mutants)
if [ "${1:-}" = "--std" ]; then
    shift
    common+=(--features std --file "$std_backend")
else
    common+=(--exclude "$std_backend")
fi
# Justified survivors (docs/mutants.md, "Survivors, justified"): one
# name per line between the markers, excluded by exact name.
justified=()
while IFS= read -r name; do
    [ -n "$name" ] && justified+=(--exclude-re "^$(printf '%s' "$name" | sed 's/[][\.*^$()+?{}|/]/\\&/g')\$")
done < <(sed -n '/<!-- justified:begin -->/,/<!-- justified:end -->/p' docs/mutants.md |
    sed -n 's/^- `\(.*\)` —.*/\1/p')

if [ "${1:-}" = "--in-diff" ]; then
    rev=$2
    max=40
    [ "${3:-}" = "--max" ] && max=$4
    mkdir -p target
    git diff "$rev" -- src > target/mutants.diff || true
    if [ ! -s target/mutants.diff ]; then
        echo "mutants: no change to src/ since $rev"
        exit 0
    fi
    install
    n=$(cargo mutants "${common[@]}" "${justified[@]}" --in-diff target/mutants.diff --list | wc -l)
    echo "mutants: $n on the lines changed since $rev"
    [ "$n" -eq 0 ] && exit 0
    shard=()
    if [ "$n" -gt "$max" ]; then
        k=$(( (n + max - 1) / max ))
        shard=(--shard "0/$k" --sharding round-robin)
        echo "mutants: testing one shard in $k (round-robin)"
    fi
    # cargo-mutants exits 2 when a mutant is missed, 3 on a timeout.
    cargo mutants "${common[@]}" "${justified[@]}" --in-diff target/mutants.diff "${shard[@]}" -- --tests
    exit $?
fi

install
mkdir -p target
set +e
cargo mutants "${common[@]}" "${justified[@]}" "$@" -- --tests
status=$?
set -e
# 0: all caught; 2: some missed; 3: some timed out. Anything else is an error.
case $status in 0|2|3) ;; *) exit $status ;; esac
python3 tools/mutants_summary.py target/mutants/mutants.out/outcomes.json docs/mutants.md
