#!/bin/sh
# `make bench`: run time against error for flexzoo's quasi-static solver and
# for CalculiX side by side (tests/bench/README.md).
#
#   run-bench.sh [RESULTS_DIR]       (default tests/bench/results)
#
# Builds nothing: `make bench` builds tests/bench/bench and the plugins and
# passes BENCH, FLEXZOO_PLUGIN_PATH and GNUPLOT. Writes into RESULTS_DIR:
# bench.csv (flexzoo and ccx rows), bench.md, levels.csv, ref-*.csv,
# work-precision-*.png, and the ccx decks and logs in ccx/; then prints
# bench.md.
#
# Takes about 9 minutes on a 2-core Xeon VM (RESULTS.md: 8 min 55 s): ~2
# min for the flexzoo sweep (520 settings, each repeated to ~0.25 s of CPU
# time), ~7 min for ccx (10 meshes, 3 runs each). Everything runs one thing
# at a time, on one core, so the timings do not disturb each other. Without
# ccx the peer is skipped with a note. The dynamic-solver part ("bench
# dynamic") takes a few seconds. CCX_ELEMENTS, CCX_REPEATS: see
# ccx/run-ccx.sh; BENCH_QUICK=1: a smoke run of the flexzoo part.
set -eu

out=${1:-tests/bench/results}
here=$(cd "$(dirname "$0")" && pwd)
bench=${BENCH:-./tests/bench/bench}
gnuplot=${GNUPLOT-gnuplot}
quick=
[ "${BENCH_QUICK:-0}" = 1 ] && quick=--quick

mkdir -p "$out"
machine=$out/machine.md
{
  echo "Machine: $(nproc) CPU(s), $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)," \
    "$(uname -srm); run $(date -u '+%Y-%m-%d %H:%M UTC')."
  echo "flexzoo $(cd "$here" && git describe --always --dirty 2>/dev/null || echo '(not a git checkout)');" \
    "ccx: $(command -v "${CCX:-ccx}" >/dev/null 2>&1 && echo "${CCX:-ccx} ($(${CCX:-ccx} -v 2>/dev/null | grep -i version | head -n 1 | sed 's/^ *//'))" || echo absent)."
} >"$machine"

t0=$(date +%s)
echo "flexzoo sweep (progress on stderr)..." >&2
"$bench" sweep "$out" $quick
echo "dynamic solver (time steps, dynamic minus quasi-static)..." >&2
"$bench" dynamic "$out"
t1=$(date +%s)
echo "CalculiX side by side..." >&2
BENCH=$bench sh "$here/ccx/run-ccx.sh" "$out"
t2=$(date +%s)

{ cat "$out/bench-flexzoo.csv"; tail -n +2 "$out/ccx.csv"; } >"$out/bench.csv"
if [ -f "$out/ccx/NOTE" ]; then
  echo "Peer: $(cat "$out/ccx/NOTE")" >>"$machine"
fi
echo "Wall time of this run: flexzoo sweep $((t1 - t0)) s, ccx $((t2 - t1)) s." >>"$machine"
"$bench" report "$out" "$machine"

if [ -n "$gnuplot" ] && command -v "$gnuplot" >/dev/null 2>&1; then
  for gp in "$out"/work-precision-*.gp; do
    (cd "$(dirname "$gp")" && "$gnuplot" "$(basename "$gp")")
  done
else
  echo "gnuplot not found: work-precision plots skipped (scripts kept)" >&2
fi

# Whole-process cost of the flexzoo CLI (plugin loading, YAML, CSV output
# included), to set beside ccx's whole-process time: the two peer hinges at
# their converged settings, median of 5.
flexzoo=${FLEXZOO:-}
if [ -n "$flexzoo" ] && [ -x "$flexzoo" ]; then
  cat >"$out/process.yaml" <<'EOY'
flexzoo: 1
defaults:
  discretization: {degree: 5, quadrature: 4, knots: graded}
  drive: {from: 0, to: 90}
  output: {every: 1, formats: [csv], plots: false,
           quantities: [torque, stiffness, icr_distance, inflection]}
cases:
  - name: leaf
    hinge: {plugin: leaf}
    discretization: {control_points: 16}
  - name: two-flexure-cross
    hinge: {plugin: two-flexure-cross}
    discretization: {control_points: 20}
EOY
  {
    echo
    echo "## Whole-process cost of the flexzoo CLI"
    echo
    echo "\`flexzoo run process.yaml\` (leaf 16 / 5 / 4 graded and two-flexure cross"
    echo "20 / 5 / 4 graded, 0-90 deg at 1 deg, torque, stiffness, Delta, delta,"
    echo "CSV written): CPU time of the whole process, median of 5, to set beside"
    echo "ccx's whole-process times above."
    echo
    for r in 1 2 3 4 5; do
      "$bench" time "$out/process.cpu" "$flexzoo" run "$out/process.yaml" \
        -o "$out/process" >/dev/null 2>&1
      cat "$out/process.cpu"
    done | sort -g | awk '{ v[NR] = $1 } END { printf "- both cases together: %.1f ms\n", 1000 * v[3] }'
  } >>"$out/bench.md"
fi
if [ -n "$flexzoo" ] && [ -x "$flexzoo" ]; then
  echo "whole-process cost of flexzoo run (process-time.sh)..." >&2
  BENCH=$bench FLEXZOO=$flexzoo sh "$here/process-time.sh" "$out" >/dev/null
  echo "cost against the size of the model (size-scaling.sh)..." >&2
  BENCH=$bench FLEXZOO=$flexzoo sh "$here/size-scaling.sh" "$out" >/dev/null
  echo "parameter studies, variants per hour (study-rate.sh)..." >&2
  FLEXZOO=$flexzoo sh "$here/study-rate.sh" "$out" >/dev/null
fi
cat "$out/bench.md"
