#!/usr/bin/env bash
# Instruction counts (callgrind, Ir) of the step and of the two interface costs of issue 11,
# for docs/performance.md's sections "Step cost" and "Rig cycle and default scenario":
#
#   step              examples/cycle_cost.rs: one internal step over the limit-cycle
#                     bench's window (10 s after 90 s), BM 80 rpm, DR 80 rpm, DR 40 rpm,
#                     vertical at solver.step 1e-4 s and 1e-3 s, and BM and DR at 80 rpm
#                     in a 45 degree well at 1e-3 s (issue 30's goals); with BASE set,
#                     the same file built at that commit too, and the ratios;
#   rig cycle         benches/rig_cycle.rs's 1 ms cycle (set hookload and top-drive speed,
#                     doStep 1 ms, get 10 Real outputs) from 30 s of the DR's limit cycle,
#                     counted only inside the cycles (its cost mode, DRILLSIM_RIG_COST):
#                     per cycle, the internal steps (Simulation::internal_step,
#                     inclusive) and
#                     the rest, bare (the steps alone), through the slave and through the
#                     exported fmi2* functions, at solver.step 1e-3 s and 1e-4 s;
#   default scenario  `drillsim simulate` (60 s of DR, a row every 0.01 s, CSV written),
#                     per thread: the main thread (its total, the stepping inside
#                     Simulation::advance_to_target_polling, the rest) and the thread that formats and
#                     writes timeseries.csv.
#
# Instruction counts are reproducible to a fraction of a percent on a shared machine,
# where wall times are not. The binaries are release builds with line tables, in their own
# target folder (first run: a few minutes).
#
# Usage: bash scripts/measure-cost.sh [CYCLES]   (default 2000 cycles per run)
#   TARGET_DIR   the build folder (default target/measure-cost); this checkout's own: a
#                folder shared with another copy of the sources can keep that copy's
#                build as up to date (cargo did so here, silently)
#   KEEP         a folder to keep the callgrind files in (default: a temporary one)
#   BASE         a commit to compare the step with (e.g. ff27dc1, issue 30's): the
#                example is built there in a temporary worktree (its own target folder,
#                target/measure-cost-base), and each row gains that commit's count and
#                the ratio
# Run from anywhere; needs valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."
CYCLES=${1:-2000}
TARGET=${TARGET_DIR:-target/measure-cost}
command -v valgrind >/dev/null || { echo "measure-cost: needs valgrind" >&2; exit 1; }
if [[ -n "${KEEP:-}" ]]; then
    mkdir -p "$KEEP"
    OUT=$(cd "$KEEP" && pwd)
else
    OUT=$(mktemp -d)
    trap 'rm -rf "$OUT"' EXIT
fi
BASE_TREE=""
cleanup_base() {
    [[ -n "$BASE_TREE" ]] || return 0
    git worktree remove --force "$BASE_TREE" >/dev/null 2>&1 || true
    rm -rf "$(dirname "$BASE_TREE")"
}

export CARGO_PROFILE_RELEASE_DEBUG=line-tables-only CARGO_PROFILE_BENCH_DEBUG=line-tables-only
cargo build --release --quiet --target-dir "$TARGET" --bin drillsim --example cycle_cost
BENCH=$(cargo bench --no-run --bench rig_cycle --target-dir "$TARGET" 2>&1 |
    grep -o '[^ (]*/deps/rig_cycle-[0-9a-f]*' | tail -1)
[[ -x "$BENCH" ]] || { echo "measure-cost: no rig_cycle bench binary" >&2; exit 1; }
BASE_BIN=""
if [[ -n "${BASE:-}" ]]; then
    # Today's example in the older tree: it uses only the API every commit has.
    BASE_TREE=$(mktemp -d)/base
    git worktree add --detach --quiet "$BASE_TREE" "$BASE"
    trap 'cleanup_base; [[ -n "${KEEP:-}" ]] || rm -rf "$OUT"' EXIT
    cp examples/cycle_cost.rs "$BASE_TREE/examples/cycle_cost.rs"
    (cd "$BASE_TREE" && cargo build --release --quiet --target-dir "$OLDPWD/target/measure-cost-base" --example cycle_cost)
    BASE_BIN=target/measure-cost-base/release/examples/cycle_cost
fi

# The total Ir of a callgrind file.
total() { awk '/^summary:/ {print $2; exit}' "$1"; }
# The inclusive Ir of the first function whose name ends in $2 (the function's own
# entry, `name [binary]`), 0 if it never ran. Run from / : inside the repository
# callgrind_annotate shortens the source paths and splits a function's entries.
inclusive() {
    (cd / && callgrind_annotate --auto=no --inclusive=yes "$1" 2>/dev/null) |
        awk -v name="$2 [" '!found && index($0, name) {gsub(",", "", $1); print $1; found=1}
                            END {if (!found) print 0}'
}
pct() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", 100 * a / b}'; }

commit=$(git rev-parse --short HEAD 2>/dev/null || echo "unknown")
git diff --quiet HEAD -- src benches 2>/dev/null || commit="$commit (with changes)"
echo "commit $commit, $CYCLES cycles per run"
echo
echo "Step over the limit cycle (Ir per internal step):"
echo
# The Ir per measured step of one run of the example $1 (a binary) with the case $2.
per_step() {
    local file="$OUT/cycle.$3.out" steps
    # shellcheck disable=SC2086 # the case is several words on purpose
    steps=$(valgrind --tool=callgrind --collect-atstart=no \
        --toggle-collect='*measured_window*' --callgrind-out-file="$file" \
        "$1" $2 2>"$file.log" | awk '{print $2}')
    echo $(($(total "$file") / steps))
}
if [[ -n "$BASE_BIN" ]]; then
    echo "| case (regulator rpm step inclination) | $BASE | now | ratio |"
    echo "| --- | --- | --- | --- |"
else
    echo "| case (regulator rpm step inclination) | now |"
    echo "| --- | --- |"
fi
for case in "0 80 1e-4 0" "1 80 1e-4 0" "1 40 1e-4 0" "0 80 1e-3 0" "1 80 1e-3 0" \
    "1 40 1e-3 0" "0 80 1e-3 45" "1 80 1e-3 45"; do
    now=$(per_step "$TARGET/release/examples/cycle_cost" "$case" "${case// /_}")
    if [[ -n "$BASE_BIN" ]]; then
        base=$(per_step "$BASE_BIN" "$case" "base.${case// /_}")
        echo "| $case | $base | $now | $(awk -v a="$now" -v b="$base" 'BEGIN {printf "%.3f", a / b}') |"
    else
        echo "| $case | $now |"
    fi
done
echo
echo "Rig cycle (Ir per cycle):"
echo
echo "| solver.step | run | cycle | internal steps | beyond them |"
echo "| --- | --- | --- | --- | --- |"
for step in 1e-3 1e-4; do
    for run in bare slave fmi2; do
        file="$OUT/rig.$run.$step.out"
        DRILLSIM_RIG_COST="$run,$step,$CYCLES" valgrind --tool=callgrind \
            --toggle-collect='*measured_cycles*' --callgrind-out-file="$file" \
            "$BENCH" >/dev/null 2>"$file.log"
        all=$(total "$file")
        # The internal steps (one body since 99eb8e3; before it two instances, the
        # general one and the BM's locked one).
        steps=$(($(inclusive "$file" "::internal_step") + $(inclusive "$file" "::general_step") +
            $(inclusive "$file" "::locked_step")))
        rest=$((all - steps))
        echo "| $step | $run | $((all / CYCLES)) | $((steps / CYCLES)) | $((rest / CYCLES)) ($(pct "$rest" "$steps") %) |"
    done
done

echo
echo "Default scenario (drillsim simulate):"
echo
file="$OUT/simulate.out"
valgrind --tool=callgrind --separate-threads=yes --callgrind-out-file="$file" \
    "$TARGET/release/drillsim" simulate --out "$OUT/simulate" >/dev/null 2>"$file.log"
csv="$OUT/simulate/timeseries.csv"
rows=$(($(wc -l <"$csv") - 1))
values=$((rows * $(head -1 "$csv" | tr ',' '\n' | wc -l)))
main="$file-01"
main_all=$(total "$main")
stepping=$(inclusive "$main" "Simulation::advance_to_target_polling")
writer=0
for f in "$file"-0[2-9]; do
    [[ -e "$f" ]] && writer=$((writer + $(total "$f")))
done
# The default scenario: 60 s at the default solver.step (2e-4 s).
steps=${STEPS:-300000}
echo "| part | Ir | per step ($steps) | per CSV value ($values in $rows rows) |"
echo "| --- | --- | --- | --- |"
echo "| whole process | $((main_all + writer)) | $(((main_all + writer) / steps)) | |"
echo "| main thread | $main_all | $((main_all / steps)) | |"
echo "| of it, stepping (advance_to_target_polling) | $stepping | $((stepping / steps)) | |"
echo "| of it, the rest (build, rows handed over, summary, files) | $((main_all - stepping)) | | $(((main_all - stepping) / values)) |"
echo "| CSV thread (formatting and writing) | $writer | | $((writer / values)) |"
