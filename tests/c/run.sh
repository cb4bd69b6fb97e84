#!/usr/bin/env bash
# The C side of the rho3 T35 C ABI, as CI runs it:
#
#   bash tests/c/run.sh
#
#  1. cargo build --release -p rho3-ffi (a no-op when current); the exported symbols of
#     librho3_trafo.so and librho3_trafo.a must be exactly those of spec par. 2.
#  2. tests/c/layout_asserts.h must be what gen_layout_asserts.sh makes of the Free Pascal
#     layout dump (pascal_ref/build/layout.txt, built with "make -C pascal_ref layout" when fpc
#     is there, or fixtures/layout/fpc_layout.txt).
#  3. The harness (tests/c/harness.c) is compiled with cc -std=c99 -Wall -Wextra -Werror
#     -pedantic against include/rho3_trafo.h and target/release/librho3_trafo.a and run: the
#     direct checks and every golden case (fixtures/points, fixtures/golden).
#  4. The header is compiled as C++ (g++ -Wall -Wextra -Werror -pedantic) and the C++ check run.
#  5. The harness again with -fsanitize=address,undefined (ASAN_OPTIONS=detect_leaks=1, UBSan
#     halting on the first report) against the same release staticlib: zero reports allowed.
#     A deliberate leak is compiled first to prove LeakSanitizer reports on this machine.
#  6. The firmware example (examples/c) is built with its Makefile and run.
#
# Environment: CC (cc), CXX (g++), RHO3_POINTS / RHO3_GOLDEN (fixtures/points, fixtures/golden),
# RHO3_NO_CARGO=1 (use the staticlib as it is), RHO3_LAYOUT_DUMP (path of a layout dump).
# Needs: gcc, g++, make, binutils (nm); fpc (Debian fp-compiler) for the layout dump.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root"

CC=${CC:-cc}
CXX=${CXX:-g++}
POINTS=${RHO3_POINTS:-fixtures/points}
GOLDEN=${RHO3_GOLDEN:-fixtures/golden}
out=target/c-harness
lib=target/release/librho3_trafo.a
so=target/release/librho3_trafo.so
libs=(-lm -lpthread -ldl)
mkdir -p "$out"
passed=0
failed=0

step() { printf '\n== %s\n' "$*"; }
ok() { passed=$((passed + 1)); printf 'ok: %s\n' "$*"; }
bad() { failed=$((failed + 1)); printf 'FAILED: %s\n' "$*"; }

step "1. staticlib and exported symbols"
if [ "${RHO3_NO_CARGO:-0}" != 1 ]; then
    cargo build --release -p rho3-ffi --quiet
fi
[ -f "$lib" ] && [ -f "$so" ] || { echo "missing $lib / $so: cargo build --release -p rho3-ffi"; exit 1; }
expected="ARC_TAN RTRANP35 TRAFO_GLOBAL TRAFO_INIT35 TRANS_ERR TRF_CNT VTRANP35 rho3_md_load_toml rho3_rtran_all rho3_rtran_all_free rho3_trans_err_text"
so_syms=$(nm -D --defined-only "$so" | awk '{print $3}' | sort | tr '\n' ' ' | sed 's/ $//')
if [ "$so_syms" = "$expected" ]; then ok "librho3_trafo.so exports exactly: $so_syms"; else
    bad "librho3_trafo.so exports: $so_syms (expected: $expected)"; fi
a_syms=$(nm -g --defined-only "$lib" 2>/dev/null | awk 'NF == 3 {print $3}' |
    grep -E '^(VTRANP35|RTRANP35|ARC_TAN|TRAFO_INIT35|TRAFO_GLOBAL|TRANS_ERR|TRF_CNT|rho3_[a-z_]+)$' |
    sort | tr '\n' ' ' | sed 's/ $//')
if [ "$a_syms" = "$expected" ]; then ok "librho3_trafo.a defines the same C symbols"; else
    bad "librho3_trafo.a C symbols: $a_syms"; fi

step "2. layout assertions against the Free Pascal layout dump"
dump=${RHO3_LAYOUT_DUMP:-}
if [ -z "$dump" ]; then
    if [ ! -f pascal_ref/build/layout.txt ] && command -v fpc >/dev/null 2>&1; then
        make -C pascal_ref layout >"$out/pascal_layout.log" 2>&1 ||
            { cat "$out/pascal_layout.log"; bad "make -C pascal_ref layout"; }
    fi
    for d in pascal_ref/build/layout.txt fixtures/layout/fpc_layout.txt; do
        if [ -f "$d" ]; then dump=$d; break; fi
    done
fi
if [ -z "$dump" ]; then
    bad "no layout dump: install fpc (apt-get install fp-compiler) or set RHO3_LAYOUT_DUMP"
else
    sh tests/c/gen_layout_asserts.sh "$dump" >"$out/layout_asserts.h"
    if cmp -s "$out/layout_asserts.h" tests/c/layout_asserts.h; then
        ok "tests/c/layout_asserts.h is current with $dump"
    else
        diff -u tests/c/layout_asserts.h "$out/layout_asserts.h" | head -40 || true
        bad "tests/c/layout_asserts.h is stale: sh tests/c/gen_layout_asserts.sh $dump > tests/c/layout_asserts.h"
    fi
fi

cflags=(-std=c99 -Wall -Wextra -Werror -pedantic -O2 -g -Iinclude -Itests/c)

step "3. C harness (cc ${cflags[*]})"
"$CC" "${cflags[@]}" tests/c/harness.c "$lib" "${libs[@]}" -o "$out/harness"
ok "compiled $out/harness"
if "$out/harness" --points "$POINTS" --golden "$GOLDEN" 2>"$out/harness.stderr"; then
    ok "C harness"
else
    tail -20 "$out/harness.stderr"
    bad "C harness"
fi

step "4. the header as C++"
cxxflags=(-std=c++11 -Wall -Wextra -Werror -pedantic -O1 -Iinclude)
"$CXX" "${cxxflags[@]}" tests/c/header_cxx.cpp "$lib" "${libs[@]}" -o "$out/header_cxx"
"$CXX" -Wall -Werror -Iinclude -fsyntax-only tests/c/header_cxx.cpp
if "$out/header_cxx"; then ok "C++ (g++ ${cxxflags[*]})"; else bad "C++ header check"; fi

step "5. C harness with -fsanitize=address,undefined"
san=(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
printf '#include <stdlib.h>\nvoid *keep;\nint main(void) { keep = malloc(7); keep = 0; return 0; }\n' \
    >"$out/leak_canary.c"
"$CC" -O0 -g "${san[@]}" "$out/leak_canary.c" -o "$out/leak_canary"
if "$out/leak_canary" 2>"$out/leak_canary.stderr"; then
    bad "LeakSanitizer did not report the canary leak: detect_leaks does not work here"
elif grep -q 'ERROR: LeakSanitizer: detected memory leaks' "$out/leak_canary.stderr"; then
    ok "LeakSanitizer reports (canary)"
else
    cat "$out/leak_canary.stderr"
    bad "the sanitizer canary failed for another reason"
fi
"$CC" "${cflags[@]/-O2/-O1}" "${san[@]}" tests/c/harness.c "$lib" "${libs[@]}" -o "$out/harness_asan"
status=0
"$out/harness_asan" --quiet --points "$POINTS" --golden "$GOLDEN" >"$out/harness_asan.stdout" \
    2>"$out/harness_asan.stderr" || status=$?
tail -2 "$out/harness_asan.stdout"
reports=$(grep -cE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|SUMMARY: (Address|Undefined)' \
    "$out/harness_asan.stderr" || true)
if [ "$status" = 0 ] && [ "$reports" = 0 ]; then
    ok "sanitised harness: 0 reports"
else
    grep -v '^rho3_md_load_toml: ' "$out/harness_asan.stderr" | head -40
    bad "sanitised harness: exit $status, $reports sanitizer report lines"
fi

step "6. firmware example (examples/c)"
if make -s -C examples/c clean all >"$out/example.log" 2>&1 &&
    target/c-example/t35_demo fixtures/md/piap120.toml >"$out/example.stdout"; then
    cat "$out/example.stdout"
    ok "examples/c"
else
    cat "$out/example.log"
    bad "examples/c"
fi

printf '\nC ABI: %d passed, %d failed\n' "$passed" "$failed"
[ "$failed" = 0 ]
