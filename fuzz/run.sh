#!/usr/bin/env bash
# Builds and runs the fuzz targets on the stable toolchain (fuzz/README.md).
#
#   bash fuzz/run.sh build                 build the three targets
#   bash fuzz/run.sh run TARGET SECONDS    fuzz TARGET from its corpus for SECONDS (new inputs
#                                          go to target/fuzz-corpus/TARGET, crashes to
#                                          fuzz/artifacts/TARGET)
#   bash fuzz/run.sh smoke [SECONDS]       every target for SECONDS (default 20): CI
#   bash fuzz/run.sh cmin TARGET           minimise fuzz/corpus/TARGET (+ new inputs) in place
#   bash fuzz/run.sh regress               run every committed corpus and artifact once
#
# libFuzzer comes from the libfuzzer-sys crate (built with the system C++ compiler); the
# coverage instrumentation is LLVM's sanitizer-coverage pass, enabled from stable RUSTFLAGS.
# RUSTFLAGS replaces .cargo/config.toml's list, so its zerocopy cfg is repeated here.
set -euo pipefail
cd "$(dirname "$0")"
TARGETS=(c_abi md_toml csv_reader)
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$(pwd)/../target/fuzz}
export RUSTFLAGS="--cfg zerocopy_derive_union_into_bytes --cfg fuzzing -Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares -Cdebug-assertions -Coverflow-checks"
# An explicit --target keeps RUSTFLAGS off build scripts and proc macros (as cargo-fuzz does).
TRIPLE=$(rustc -vV | sed -n 's/^host: //p')
bin() { echo "$CARGO_TARGET_DIR/$TRIPLE/release/$1"; }

build() { cargo build --release --bins --target "$TRIPLE"; }

run() {
    local t=$1 secs=$2
    mkdir -p "corpus/$t" "artifacts/$t" "../target/fuzz-corpus/$t"
    "$(bin "$t")" -max_total_time="$secs" -print_final_stats=1 -rss_limit_mb=2048 \
        -artifact_prefix="artifacts/$t/" "../target/fuzz-corpus/$t" "corpus/$t"
}

case ${1:-} in
    build) build ;;
    run) build; run "$2" "$3" ;;
    smoke)
        build
        for t in "${TARGETS[@]}"; do run "$t" "${2:-20}"; done ;;
    cmin)
        build
        t=$2
        mkdir -p "corpus/$t.min"
        "$(bin "$t")" -merge=1 "corpus/$t.min" "corpus/$t" "../target/fuzz-corpus/$t"
        rm -rf "corpus/$t" && mv "corpus/$t.min" "corpus/$t" ;;
    regress)
        build
        for t in "${TARGETS[@]}"; do
            files=(corpus/"$t"/* artifacts/"$t"/*)
            existing=()
            for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
            [ ${#existing[@]} -gt 0 ] || continue
            log=$CARGO_TARGET_DIR/regress_$t.log
            if ! "$(bin "$t")" "${existing[@]}" >"$log" 2>&1; then
                tail -60 "$log"
                echo "fuzz regress: $t failed on a committed input"
                exit 1
            fi
            echo "fuzz regress: $t: ${#existing[@]} committed inputs replayed, no failure"
        done ;;
    *) sed -n '2,14p' "$0"; exit 2 ;;
esac
