#!/usr/bin/env bash
# The cost of the wall's friction along the pipe (docs/model.md 17) per element-step, for
# docs/performance.md's section "Friction along the pipe": callgrind instructions (Ir) and
# paired, interleaved CPU times of `drillsim simulate` on docs/well/well.json (BM, 60 rpm,
# 100 kN) with and without its survey, at N = 100 and N = 200 elements. Per step: the
# difference of a 0.4 s and a 0.2 s run (1000 steps at the 2e-4 s step: the set-up and
# the first rows cancel); per element-step: the difference of N = 200 and N = 100 over 100.
# The times: 20 s runs, PAIRS interleaved pairs (default 3), the least of each.
#
# Usage: bash scripts/measure-wall-cost.sh   (needs valgrind; TARGET_DIR as measure-cost.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
TARGET=${TARGET_DIR:-target/measure-cost}
PAIRS=${PAIRS:-3}
command -v valgrind >/dev/null || { echo "measure-wall-cost: needs valgrind" >&2; exit 1; }
cargo build --release --quiet --target-dir "$TARGET" --bin drillsim
BIN="$TARGET/release/drillsim"
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# The scenario at `n` elements, with (1) or without (0) the survey, lasting `d` s.
scenario() {
    python3 - "$1" "$2" "$3" "$OUT/s_$1_$2_$3.json" <<'PY'
import json, sys
n, surveyed, d, path = int(sys.argv[1]), sys.argv[2] == "1", float(sys.argv[3]), sys.argv[4]
s = json.load(open("docs/well/well.json"))
s.update(duration=d, window=[0, d], output_interval=0.1)
p = s["parameters"]
p["string.elements"] = n
p["regulator.enabled"] = False
if not surveyed:
    for k in ("well.survey", "well.mu_static", "well.mu_kinetic", "well.M_ds"):
        p.pop(k, None)
json.dump(s, open(path, "w"))
PY
    echo "$OUT/s_$1_$2_$3.json"
}
ir() {
    valgrind --tool=callgrind --callgrind-out-file="$OUT/cg" "$BIN" simulate --scenario "$1" \
        --out "$OUT/run" >/dev/null 2>&1
    awk '/^summary:/ {print $2; exit}' "$OUT/cg"
}
seconds() {
    local t0 t1
    t0=$(date +%s.%N)
    "$BIN" simulate --scenario "$1" --out "$OUT/run" >/dev/null 2>&1
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", b - a}'
}
printf '| | without survey | with survey |\n| --- | --- | --- |\n'
declare -A step
for n in 100 200; do
    for s in 0 1; do
        a=$(ir "$(scenario $n $s 0.2)")
        b=$(ir "$(scenario $n $s 0.4)")
        step[$n,$s]=$(( (b - a) / 1000 ))
    done
    printf '| Ir per step, N = %d | %d | %d |\n' "$n" "${step[$n,0]}" "${step[$n,1]}"
done
per() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", (b - a) / 100}'; }
printf '| Ir per element-step | %s | %s |\n' "$(per "${step[100,0]}" "${step[200,0]}")" \
    "$(per "${step[100,1]}" "${step[200,1]}")"
declare -A best
for k in $(seq "$PAIRS"); do
    for n in 100 200; do
        for s in 0 1; do
            t=$(seconds "$(scenario $n $s 20)")
            cur=${best[$n,$s]:-1e9}
            best[$n,$s]=$(awk -v a="$t" -v b="$cur" 'BEGIN {print (a < b) ? a : b}')
        done
    done
done
ns() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", (b - a) / 100 / 100000 * 1e9}'; }
printf '| ns per element-step (20 s runs, least of %d interleaved) | %s | %s |\n' "$PAIRS" \
    "$(ns "${best[100,0]}" "${best[200,0]}")" "$(ns "${best[100,1]}" "${best[200,1]}")"
