#!/usr/bin/env bash
# Fuzz every grasp2d target for SECONDS each (libFuzzer via cargo-fuzz) and print the
# number of executions. Exit status 1 if any target found a crash; the input is saved
# under fuzz/artifacts/<target>/ and the log tail (panic message, backtrace) is printed.
#
# Usage: fuzz/run.sh [SECONDS]          (default 30)
#   FUZZ_SANITIZER=none|address        (default address; none is faster — grasp2d itself
#                                       has no unsafe code)
#   FUZZ_TOOLCHAIN=stable              (skip nightly: stable with RUSTC_BOOTSTRAP=1)
#
# libFuzzer's instrumentation needs nightly rustc flags (-Zsanitizer). A nightly
# toolchain is used when rustup has one or can install one; otherwise stable is run with
# RUSTC_BOOTSTRAP=1, as cargo-fuzz users do where nightly cannot be downloaded.
# New inputs go to fuzz/work/<target>/ (ignored by git); fuzz/corpus/<target>/ holds the
# committed seeds and is only read.
set -euo pipefail

secs="${1:-30}"
if ! [[ "$secs" =~ ^[0-9]+$ ]]; then
    echo "usage: $0 SECONDS" >&2
    exit 2
fi
cd "$(dirname "${BASH_SOURCE[0]}")"

if ! cargo fuzz --version >/dev/null 2>&1; then
    echo "installing cargo-fuzz from crates.io" >&2
    cargo install cargo-fuzz --locked
fi

toolchain=()
if [[ "${FUZZ_TOOLCHAIN:-}" == stable ]]; then
    toolchain=(+stable)
    export RUSTC_BOOTSTRAP=1
elif rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
    toolchain=(+nightly)
elif timeout 300 rustup toolchain install nightly --profile minimal >/dev/null 2>&1; then
    toolchain=(+nightly)
else
    echo "no nightly toolchain: using stable with RUSTC_BOOTSTRAP=1" >&2
    export RUSTC_BOOTSTRAP=1
fi
sanitizer="${FUZZ_SANITIZER:-address}"
flags=(--release --debug-assertions --sanitizer "$sanitizer")

status=0
summary=()
for target in ${FUZZ_TARGETS:-json_front_end quality fourth_finger synthesis_scale svg_outline}; do
    mkdir -p "work/$target"
    cargo "${toolchain[@]}" fuzz build "${flags[@]}" "$target"
    log="work/$target.log"
    dict=()
    if [[ -f "$target.dict" ]]; then
        dict=(-dict="$target.dict")
    fi
    # -timeout: one input may use the whole of a documented work bound, and the longest is
    # synthesize's MAX_BOXES (a 3-edge sliver, [[5, 0.075], [0.296, 2.247], [0.797, 1.4e8]],
    # takes 5.9 s natively and over 10 s in this build; issue 9's note records it as a defect
    # of the search, not of the bound). A hang still fails, after 120 s.
    if cargo "${toolchain[@]}" fuzz run "${flags[@]}" "$target" "work/$target" "corpus/$target" -- \
        -max_total_time="$secs" -max_len=4096 -timeout=120 -rss_limit_mb=2048 "${dict[@]}" \
        -print_final_stats=1 >"$log" 2>&1; then
        result=ok
    else
        result=CRASH
        status=1
        tail -n 80 "$log"
    fi
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    summary+=("$target: $result, $execs executions in ${secs}s (log: fuzz/$log)")
done
printf '%s\n' "${summary[@]}"
exit "$status"
