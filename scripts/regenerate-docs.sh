#!/usr/bin/env bash
# Regenerates every report in docs/ that shows results of the model, with the release
# binary, one after the other, and prints one line per report with its wall time, its CPU
# time (all threads) and the load average after it:
#
#   variables            docs/variables.md, the model descriptions and the C header
#   stability-*          docs/maps/stability-{defaults,heavy-damping,tuned} (linear maps)
#   deviated-*           docs/studies/deviated-{defaults,tuned}
#   interbedded-*        docs/studies/interbedded-{defaults,flat,tuned}
#   regimes-*            docs/maps/regimes-{defaults,tuned}
#   question-*           docs/question/map, docs/question/map-tuned (the worked example)
#   distributed          docs/studies/distributed (N = 1 against 20 pipe elements)
#   footage              docs/studies/footage (bit runs to a dull wear flat, BM against DR)
#   topdrive             docs/studies/topdrive (stick-slip under the ideal, a stiff and a soft top drive)
#   well                 docs/studies/well (the surveyed well of docs/well/well.json against its vertical twin)
#   work-precision       docs/performance.md (its generated part) and docs/performance/
#
# The commands are those docs/analysis.md lists. Not regenerated here: the README's
# benchmark table (criterion, `cargo bench`) and the hand-measured numbers of
# docs/hardening.md and docs/cosimulation.md.
#
# Usage: bash scripts/regenerate-docs.sh [NAME...]   (default: all, in the order above)
# Each report's output goes to target/regenerate-docs/NAME.log; a failing report prints
# the end of its log and stops the script with its exit status. Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/.."

ALL=(variables
  stability-defaults stability-heavy-damping stability-tuned
  deviated-defaults deviated-tuned
  interbedded-defaults interbedded-flat interbedded-tuned
  regimes-defaults regimes-tuned
  question-default-tool question-tuned-tool
  distributed
  footage
  topdrive
  well
  work-precision)
TUNED=docs/tuned-regulator.json
HEAVY=docs/maps/heavy-torsional-damping.json
QUESTION=docs/question/bha.json

# The arguments of `drillsim` for one report.
command_of() {
  case "$1" in
    variables) echo "fmu --write-generated" ;;
    stability-defaults) echo "stability --out docs/maps/stability-defaults" ;;
    stability-heavy-damping) echo "stability --scenario $HEAVY --out docs/maps/stability-heavy-damping" ;;
    stability-tuned) echo "stability --scenario $TUNED --out docs/maps/stability-tuned" ;;
    deviated-defaults) echo "study deviated --out docs/studies/deviated-defaults" ;;
    deviated-tuned) echo "study deviated --scenario $TUNED --out docs/studies/deviated-tuned" ;;
    interbedded-defaults) echo "study interbedded --out docs/studies/interbedded-defaults" ;;
    interbedded-flat) echo "study interbedded --profile flat --out docs/studies/interbedded-flat" ;;
    interbedded-tuned) echo "study interbedded --scenario $TUNED --out docs/studies/interbedded-tuned" ;;
    regimes-defaults) echo "study regimes --out docs/maps/regimes-defaults" ;;
    regimes-tuned) echo "study regimes --scenario $TUNED --out docs/maps/regimes-tuned" ;;
    question-default-tool) echo "map --scenario $QUESTION --wob 10:60:11#klbf --rpm 40:200:9 --out docs/question/map" ;;
    question-tuned-tool) echo "map --scenario $QUESTION --set regulator.F_pre=100e3 --set regulator.D=5e5 --wob 10:60:11#klbf --rpm 40:200:9 --out docs/question/map-tuned" ;;
    distributed) echo "study distributed --out docs/studies/distributed" ;;
    footage) echo "study footage --out docs/studies/footage" ;;
    topdrive) echo "study topdrive --out docs/studies/topdrive" ;;
    well) echo "study well --out docs/studies/well" ;;
    work-precision) echo "study work-precision --out docs" ;;
    *) return 1 ;;
  esac
}

names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  names=("${ALL[@]}")
fi
for name in "${names[@]}"; do
  if ! command_of "$name" >/dev/null; then
    echo "error: unknown report '$name'; one of: ${ALL[*]}" >&2
    exit 2
  fi
done

LOGS=target/regenerate-docs
mkdir -p "$LOGS"
load() { cut -d ' ' -f 1-3 /proc/loadavg 2>/dev/null || echo "?"; }
since() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

cargo build --release --locked --quiet
BIN=target/release/drillsim
echo "regenerating ${#names[@]} report(s) with $BIN ($(nproc) cores, load average $(load))"
total_start=$(date +%s.%N)
for name in "${names[@]}"; do
  read -r -a args <<<"$(command_of "$name")"
  # A `#` inside an argument stands for a space (a grid's unit: `10:60:11#klbf`).
  args=("${args[@]//#/ }")
  start=$(date +%s.%N)
  status=0
  # The report's CPU time (user + system, all threads) beside its wall time: on a shared
  # machine the wall time alone does not say whether the report used its cores.
  cpu=$( { TIMEFORMAT='%U %S'; time "$BIN" "${args[@]}" </dev/null >"$LOGS/$name.log" 2>&1; } 2>&1) || status=$?
  wall=$(since "$start")
  cpu=$(awk -v t="$cpu" 'BEGIN { split(t, a, " "); printf "%.1f", a[1] + a[2] }')
  if [ "$status" -ne 0 ]; then
    printf '%-24s FAILED (exit %d) after %s s: drillsim %s\n' "$name" "$status" "$wall" "${args[*]}" >&2
    tail -n 20 "$LOGS/$name.log" >&2
    exit "$status"
  fi
  printf '%-24s %8s s wall %8s s CPU   load %s\n' "$name" "$wall" "$cpu" "$(load)"
done
printf '%-24s %8s s\n' "total" "$(since "$total_start")"
