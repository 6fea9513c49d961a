#!/bin/sh
# Whole-process cost of `flexzoo run` (issue 3's speed target): the five
# static hinges of share/scenarios/paper.yaml and of converged.yaml, 0-90 deg
# at 1 deg output, CSV written, no plots; once with torque and the body-2
# reference point (the engine's own output), once with all six quantities
# of paper.yaml (torque, stiffness, both centrodes, Delta, inflection).
#
#   process-time.sh [OUT_DIR]        (default tests/bench/results)
#
# `make bench-process` passes BENCH (tests/bench/bench), FLEXZOO (the
# program) and FLEXZOO_PLUGIN_PATH. Writes OUT_DIR/process.md and prints it.
# The scenarios are cut from the shipped files, so they cannot drift from
# them: the dynamic cases of paper.yaml dropped, output replaced. Each
# figure is the median of RUNS (default 50) runs after two warm-up runs,
# rerunning into the same output directory as a user would; wall time from
# fork to exit, CPU time from the child's rusage. Takes about 20 s.
set -eu

out=${1:-tests/bench/results}
here=$(cd "$(dirname "$0")" && pwd)
scen=$here/../../share/scenarios
bench=${BENCH:-./tests/bench/bench}
flexzoo=${FLEXZOO:-./flexzoo}
runs=${RUNS:-50}
work=$out/process
mkdir -p "$work"

# scenario SOURCE QUANTITIES > FILE: the static cases of SOURCE with the
# output replaced (the quantities list may span lines in SOURCE).
scenario() {
  awk -v q="$2" '
    /^  # The same hinges, dynamically\./ { exit }
    skip { if ($0 ~ /\]/) skip = 0; next }
    /^    quantities:/ { print "    quantities: [" q "]"; if ($0 !~ /\]/) skip = 1; next }
    /^    formats:/ { print "    formats: [csv]"; next }
    /^    plots:/ { print "    plots: false"; next }
    { print }' "$1"
}

torque="torque, reference_point"
all="torque, stiffness, fixed_centrode, moving_centrode, icr_distance, inflection"
{
  echo "## Whole-process cost of \`flexzoo run\`"
  echo
  echo "$(nproc) CPU(s), $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1);" \
    "flexzoo $(cd "$here" && git describe --always --dirty 2>/dev/null || echo '(not a git checkout)');" \
    "$(date -u '+%Y-%m-%d %H:%M UTC'). Five static hinges, 0-90 deg at 1 deg," \
    "CSV and CASE.json written, no plots; median of $runs runs (wall, from" \
    "fork to exit; CPU, user + system), fastest wall in brackets."
  echo
  echo "| settings | quantities | wall ms | CPU ms |"
  echo "|---|---|---:|---:|"
  for s in paper converged; do
    for q in torque all; do
      eval "list=\$$q"
      f=$work/$s-$q.yaml
      scenario "$scen/$s.yaml" "$list" >"$f"
      n=$("$flexzoo" check "$f" | sed -n 's/.*ok, \([0-9]*\) cases*$/\1/p')
      [ "$n" = 5 ] || { echo "process-time.sh: $f has ${n:-no} cases, not 5" >&2; exit 1; }
      set -- $("$bench" process "$runs" "$flexzoo" run -q "$f" -o "$work/$s-$q")
      echo "| $s | $list | $1 ($2) | $3 |"
    done
  done
} >"$out/process.md"
cat "$out/process.md"
