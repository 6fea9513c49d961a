#!/bin/sh
# Cost of the design quantities (issue 13): share/scenarios/converged.yaml
# with torque alone, with torque and stress, and with torque, stress and
# shape (at its defaults: 41 points per beam every 15 deg, the rows
# formatted as CASE-shape.csv would be), in-process (`bench solve`, the five
# quasi-static hinges, every row's quantities, no file writes but the shape
# formatting).
#
#   quantity-cost.sh [OUT_DIR]        (default tests/bench/results)
#
# `make bench-quantities` passes BENCH and FLEXZOO_PLUGIN_PATH. The three
# variants are timed in turn, ROUNDS times (default 15), each as the
# fastest of 15 solves: on a shared machine the ratios of one round are
# compared (their median), and the fastest time of each variant. Writes
# OUT_DIR/quantities.md and prints it. About a minute.
set -eu

out=${1:-tests/bench/results}
here=$(cd "$(dirname "$0")" && pwd)
bench=${BENCH:-./tests/bench/bench}
rounds=${ROUNDS:-15}
work=$out/quantities
mkdir -p "$work"

conv=$here/../../share/scenarios/converged.yaml
i=0
for q in "torque" "torque, stress" "torque, stress, shape"; do
  i=$((i + 1))
  sed -e "s/^    quantities: \[torque, stiffness.*/    quantities: [$q]/" \
    -e '/^                 icr_distance, inflection\]/d' "$conv" >"$work/v$i.yaml"
  grep -q "quantities: \[$q\]" "$work/v$i.yaml" || {
    echo "quantity-cost.sh: cannot rewrite the quantities of $conv" >&2
    exit 1
  }
done

r=0
: >"$work/times.txt"
while [ $r -lt "$rounds" ]; do
  r=$((r + 1))
  line=
  for i in 1 2 3; do
    t=$("$bench" solve 15 "$work/v$i.yaml" | cut -d' ' -f2)
    line="$line $t"
  done
  echo "$line" >>"$work/times.txt"
done

awk -v rounds="$rounds" '
  { for (i = 1; i <= 3; ++i) { t[NR, i] = $i; if (NR == 1 || $i < m[i]) m[i] = $i }
    r2[NR] = $2 / $1; r3[NR] = $3 / $2 }
  function median(a, n,   i, j, x) {
    for (i = 2; i <= n; ++i) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; --j) a[j + 1] = a[j]; a[j + 1] = x }
    return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
  END {
    print "# Cost of stress and shape on converged.yaml (five hinges, 0-90 deg at 1 deg)"
    print ""
    printf "%d rounds; CPU ms of the five quasi-static solves, fastest of 15 per round.\n\n", NR
    print "| quantities | fastest ms | median ratio of a round |"
    print "|---|---:|---:|"
    printf "| torque | %.2f | 1 |\n", m[1]
    printf "| torque, stress | %.2f | %.3f over torque |\n", m[2], median(r2, NR)
    printf "| torque, stress, shape | %.2f | %.3f over torque, stress |\n", m[3], median(r3, NR)
  }' "$work/times.txt" >"$out/quantities.md"
cat "$out/quantities.md"
