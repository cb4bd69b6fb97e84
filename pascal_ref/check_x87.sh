#!/bin/sh
# check_x87.sh BUILD: fail when an object of the T35 units or programs (BUILD/t35*.o)
# computes with an x87 transcendental instruction or calls a transcendental routine of
# FPC's RTL. Their results differ in the last bits between CPU vendors; the reference
# uses unit T35_MATH (libm's algorithms in IEEE double) instead (README.md, "Portable
# math"). Plain x87 loads, stores and FRNDINT (INT, exact) are allowed.
set -eu
build=${1:-build}
insns='fsin|fcos|fsincos|fptan|fpatan|fyl2x|fyl2xp1|f2xm1'
# FPC's System routines (fpc_<name>_real) and the Math unit's (MATH_$$_<NAME>$...).
calls='fpc_(sin|cos|arctan|ln|exp|tan)_real|MATH_\$\$_(ARCCOS|ARCSIN|ARCTAN2|TAN|COTAN|SEC|CSC|SINCOS|POWER|INTPOWER|HYPOT|LOG10|LOG2|LOGN|LNXP1|SINH|COSH|TANH|ARCSINH|ARCCOSH|ARCTANH|ARCCOT|ARCSEC|ARCCSC)\$'
n=0
bad=0
for o in "$build"/t35*.o; do
  n=$((n + 1))
  hits=$(objdump -d "$o" | grep -E "[[:space:]]($insns)([[:space:]]|$)" || true)
  if [ -n "$hits" ]; then
    echo "check-x87: $o has x87 transcendental instructions:" >&2
    echo "$hits" >&2
    bad=1
  fi
  refs=$(nm -u "$o" | grep -E "$calls" || true)
  if [ -n "$refs" ]; then
    echo "check-x87: $o calls transcendental RTL routines:" >&2
    echo "$refs" >&2
    bad=1
  fi
done
if [ "$n" -eq 0 ]; then
  echo "check-x87: no $build/t35*.o: build the reference first (make -C pascal_ref)" >&2
  exit 2
fi
if [ "$bad" -ne 0 ]; then
  exit 1
fi
echo "check-x87: $n objects, no x87 transcendental instruction ($insns), no call to the RTL's"
