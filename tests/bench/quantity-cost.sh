#!/bin/sh
# Cost of the design quantities (issues 13 and 14):
# share/scenarios/converged.yaml with torque alone, with torque and stress,
# and with torque, stress and shape (at its defaults: 41 points per beam
# every 15 deg, the rows formatted as CASE-shape.csv would be); with its six
# quantities, and with support_stiffness added; and a load-controlled path
# against a rotation path of as many rows (the leaf and the two-flexure
# cross: 91 rows of reference_point and fixed_centrode, the rotation
# 0-90 deg, the load path a tip force walking 0-1). In-process (`bench
# solve`, no file writes but the shape formatting).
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

conv=$here/../../share/scenarios/converged-fixed.yaml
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

# 4, 5: the six quantities, and with the support stiffness.
cp "$conv" "$work/v4.yaml"
sed -e 's/^                 icr_distance, inflection\]/                 icr_distance, inflection, support_stiffness]/' \
  "$conv" >"$work/v5.yaml"
grep -q "inflection, support_stiffness]" "$work/v5.yaml" || {
  echo "quantity-cost.sh: cannot add support_stiffness to $conv" >&2
  exit 1
}
# 6, 7: rotation path and load path, 91 rows each.
cat >"$work/v6.yaml" <<'EOF'
flexzoo: 1
defaults:
  discretization: {control_points: 20, degree: 5, quadrature: 4, knots: graded}
  solver: {tolerance: 1e-10}
  output: {every: 1, quantities: [reference_point, fixed_centrode]}
  drive: {from: 0, to: 90}
cases:
  - {name: leaf, hinge: {plugin: leaf}}
  - {name: cross, hinge: {plugin: two-flexure-cross}}
EOF
cat >"$work/v7.yaml" <<'EOF'
flexzoo: 1
defaults:
  discretization: {control_points: 20, degree: 5, quadrature: 4, knots: graded}
  solver: {tolerance: 1e-10}
  output: {every: 0.011111111111111112, quantities: [reference_point, fixed_centrode]}
  drive: {kind: load, from: 0, to: 1}
cases:
  - {name: leaf, hinge: {plugin: leaf}, loads: [{force: [0, 13.3]}]}
  - {name: cross, hinge: {plugin: two-flexure-cross}, loads: [{moment: 40}]}
EOF

r=0
: >"$work/times.txt"
while [ $r -lt "$rounds" ]; do
  r=$((r + 1))
  line=
  for i in 1 2 3 4 5 6 7; do
    t=$("$bench" solve 15 "$work/v$i.yaml" | cut -d' ' -f2)
    line="$line $t"
  done
  echo "$line" >>"$work/times.txt"
done

awk -v rounds="$rounds" '
  { for (i = 1; i <= 7; ++i) { t[NR, i] = $i; if (NR == 1 || $i < m[i]) m[i] = $i }
    r2[NR] = $2 / $1; r3[NR] = $3 / $2; r5[NR] = $5 / $4; r7[NR] = $7 / $6 }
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
    printf "| the six of converged.yaml | %.2f | 1 |\n", m[4]
    printf "| the six and support_stiffness | %.2f | %.3f over the six |\n", m[5], median(r5, NR)
    printf "| rotation path, leaf and cross, 91 rows | %.2f | 1 |\n", m[6]
    printf "| load path, leaf and cross, 91 rows | %.2f | %.3f over the rotation path |\n", m[7], median(r7, NR)
  }' "$work/times.txt" >"$out/quantities.md"
cat "$out/quantities.md"
