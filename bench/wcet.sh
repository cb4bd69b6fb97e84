#!/usr/bin/env bash
# Worst-case cost of one call (docs/performance.md, "Worst-case cost"):
#
#   bash bench/wcet.sh        # about 3 minutes here; needs valgrind (apt-get install valgrind)
#
# 1. tests/firmware/run.sh builds the no_std (firmware) staticlib and generates the cases
#    (gen/cases.h: every golden case of the Pascal reference, the singular sets among them, and
#    every rho3_rtran_all pose) and the machine data (gen/md_all.h).
# 2. bench/c/wcet.c runs each call of that set, plus random working-range poses with old
#    values near, far and turned 180 degrees on axes 4 and 6, alone between
#    CALLGRIND_ZERO_STATS and CALLGRIND_DUMP_STATS under valgrind --tool=callgrind
#    --combine-dumps=yes: one dump, one call, its instructions exactly and repeatably.
# 3. Prints per entry point and category the count, mean and maximum instructions per call
#    and the case of the maximum, then the analytic bound of RTRANP35 and rho3_rtran_all from
#    the iteration limits (rtran_iteration_bound(MAX_ITER) residual evaluations) and the
#    largest cost per evaluation measured on a fallback call.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || {
    apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y valgrind
}
out=target/wcet
mkdir -p "$out"
bash tests/firmware/run.sh >"$out/firmware.log" 2>&1 || { tail -20 "$out/firmware.log"; exit 1; }
gcc -std=c99 -O2 -Wall -Wextra -Werror -Iinclude -Itests/firmware -Itarget/firmware/gen bench/c/wcet.c \
    target/nostd/release/librho3_trafo.a -o "$out/wcet"
valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" --combine-dumps=yes \
    --dump-instr=no --compress-strings=yes --compress-pos=yes "$out/wcet" >"$out/labels.txt" \
    2>"$out/valgrind.log"
n=$(wc -l <"$out/labels.txt")
awk '/^totals:/ {print $2}' "$out/cg.out" | head -n "$n" | paste -d' ' - "$out/labels.txt" \
    >"$out/per_call.txt"
rm -f "$out/cg.out" # 400 MB; per_call.txt keeps what matters
[ "$(wc -l <"$out/per_call.txt")" = "$n" ] || { echo "wcet: dumps and calls differ" >&2; exit 1; }
printf '\n%s\n' "instructions per call (x86-64, valgrind --tool=callgrind; per_call.txt: Ir EP CATEGORY ID ITER)"
printf '%-16s %-12s %6s %9s %9s  %s\n' "entry point" "category" "calls" "mean" "max" "case of the max (RTRANP35: IK_ITER or -code; rho3_rtran_all: solutions)"
awk '{k = $2 " " $3; n[k]++; s[k] += $1; if ($1 > m[k]) {m[k] = $1; w[k] = $4 " (" $5 ")"}}
     END {for (k in n) {split(k, p, " "); printf "%-16s %-12s %6d %9.0f %9d  %s\n", p[1], p[2], n[k], s[k] / n[k], m[k], w[k]}}' \
    "$out/per_call.txt" | sort
max_iter=30     # DEFAULT_MAX_ITER
candidates=56   # ik::all::MAX_CANDIDATES (48) + ik::continuum::MAX_SHARED_STARTS (8)
charts=16       # ik::all::MAX_CHARTS: isolations of one solve_all (one per RTRANP35 or rho3_rtran_all)
splits=2048     # ik::bernstein::MAX_SPLITS: halvings of one isolation
halving=1260    # instructions per halving: split, both classifications and their refinements,
                # measured under callgrind (docs/performance.md, "The analytic bound")
awk -v it=$max_iter -v cand=$candidates -v ch=$charts -v sp=$splits -v hv=$halving '
    $2 == "RTRANP35" && $5 >= it && $1 / $5 > c {c = $1 / $5; w = $4 " (" $1 " instructions, " $5 " evaluations)"}
    $2 == "RTRANP35" && $1 > mr {mr = $1}
    $2 == "rho3_rtran_all" && $1 > ma {ma = $1}
    $2 == "VTRANP35" && $1 > mv {mv = $1}
    END {
        br = (2 + cand) * it; ba = cand * it; iso = ch * sp * hv
        printf "\ncost per residual evaluation, largest on a fallback call (>= %d evaluations): %.0f instructions, %s\n", it, c, w
        printf "isolation: %d charts x %d halvings x %d instructions = %.1f M instructions at most\n", ch, sp, hv, iso / 1e6
        printf "analytic bound RTRANP35:       (2 + %d) x %d = %d evaluations x %.0f + isolation = %.1f M instructions (measured max %.2f M)\n", cand, it, br, c, (br * c + iso) / 1e6, mr / 1e6
        printf "analytic bound rho3_rtran_all: %d x %d = %d evaluations x %.0f + isolation = %.1f M instructions (measured max %.2f M)\n", cand, it, ba, c, (ba * c + iso) / 1e6, ma / 1e6
        printf "VTRANP35: no data-dependent loop; measured max %d instructions\n", mv
    }' "$out/per_call.txt"
