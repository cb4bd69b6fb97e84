#!/usr/bin/env bash
# Speed against the Pascal reference and Orocos KDL, in one run, on one pose set.
#
#   bash bench/peers.sh                 # 100,000 poses, 4 interleaved rounds
#   PEERS_N=20000 PEERS_ROUNDS=2 bash bench/peers.sh
#
# On a fresh Debian machine it installs what it needs (apt-get: fp-compiler, g++, make,
# pkg-config, liborocos-kdl-dev), then:
#  1. builds the Rust C library (cargo build --release -p rho3-ffi) and rho3-peers;
#  2. builds the harnesses (bench/Makefile): the Rust staticlib, the Pascal reference twice
#     (pascal_ref/Makefile's FPCFLAGS, and -O3 without checks), Orocos KDL;
#  3. writes the pose set once (rho3-peers gen, fixed seed; target/peers/poses.bin, not checked
#     in): PEERS_N reachable poses of bench/peers_md.toml with old values within ±0.573° of the
#     solution, plus the VTRAN inputs;
#  4. runs every implementation on the same poses in PEERS_ROUNDS rounds, each round one slice
#     of the set per implementation in turn, so that a change of the shared machine's load
#     hits all of them alike;
#  5. prints one RESULT line per implementation and operation, the ORIENT lines, the ratios to
#     Rust of this run and the issue's targets, and draws target/peers/peers.png.
# Timing method: bench/c/peers.h. Figures and their reading: docs/performance.md.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
N=${PEERS_N:-100000}
ROUNDS=${PEERS_ROUNDS:-4}
OUT=$root/target/peers
RUN=$OUT/run

say() { printf '== %s\n' "$*" >&2; }

say "install"
need=()
command -v fpc >/dev/null || need+=(fp-compiler)
command -v cc >/dev/null || need+=(gcc)
command -v g++ >/dev/null || need+=(g++)
command -v make >/dev/null || need+=(make)
command -v pkg-config >/dev/null || need+=(pkg-config)
pkg-config --exists orocos-kdl 2>/dev/null || need+=(liborocos-kdl-dev)
if [ ${#need[@]} -gt 0 ]; then
    say "apt-get install ${need[*]}"
    apt-get update >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y "${need[@]}" >&2
fi

say "build"
cargo build --release -p rho3-ffi -p rho3-bench >&2
make -s -C bench OUT="$OUT" >&2

say "pose set: $N poses"
"$root/target/release/rho3-peers" gen bench/peers_md.toml "$N" "$OUT/poses.bin" >&2

say "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
rm -rf "$RUN"
mkdir -p "$RUN"
impls=(rust pascal pascal_o3 kdl_nr_jl kdl_lma)
bin_of() {
    case $1 in
        kdl_*) echo "$OUT/peers_kdl" ;;
        *) echo "$OUT/peers_$1" ;;
    esac
}
for ((r = 0; r < ROUNDS; r++)); do
    from=$((N * r / ROUNDS))
    to=$((N * (r + 1) / ROUNDS))
    for i in "${impls[@]}"; do
        say "round $((r + 1))/$ROUNDS: $i, poses $from..$((to - 1))"
        "$(bin_of "$i")" "$OUT/poses.bin" "$from" "$to" "$RUN" "$i"
    done
done

say "report"
"$root/target/release/rho3-peers" report "$RUN" "$OUT/peers.png"
