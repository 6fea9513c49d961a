#!/bin/sh
# Cost against the size of the model (issue 11): memory and time of
# `flexzoo run` for 250, 1 000, 4 000 and 10 000 control points per beam,
# torque alone and the paper's six quantities, 0-2 deg at 1 deg output
# (the issue's measurement), graded knots, degree 5. The two-flexure cross
# (the issue's hinge), the leaf and the circular notch.
#
#   size-scaling.sh [OUT_DIR]        (default tests/bench/results)
#
# `make bench-size` passes BENCH (tests/bench/bench), FLEXZOO (the program)
# and FLEXZOO_PLUGIN_PATH. Writes OUT_DIR/size.md and prints it. Each time
# is the median of RUNS (default 3) whole-process runs after two warm-up
# runs (wall, fork to exit), the memory the largest resident set. About a
# minute.
set -eu

out=${1:-tests/bench/results}
here=$(cd "$(dirname "$0")" && pwd)
bench=${BENCH:-./tests/bench/bench}
flexzoo=${FLEXZOO:-./flexzoo}
runs=${RUNS:-3}
work=$out/size
mkdir -p "$work"

six="torque, stiffness, fixed_centrode, moving_centrode, icr_distance, inflection"

# json KEY FILE: the first number after "KEY": in FILE.
json() { sed -n "s/.*\"$1\": \([0-9.e+-]*\).*/\1/p" "$2" | head -n 1; }

{
  echo "## Cost against the size of the model"
  echo
  echo "$(nproc) CPU(s), $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1);" \
    "flexzoo $(cd "$here" && git describe --always --dirty 2>/dev/null || echo '(not a git checkout)');" \
    "$(date -u '+%Y-%m-%d %H:%M UTC'). \`flexzoo run\`, 0-2 deg at 1 deg output," \
    "graded knots, degree 5; whole process, median of $runs runs (wall," \
    "fork to exit) and the largest resident set. *per factorisation*: the" \
    "solve's wall time (CASE.json) over its factorisations, which removes the" \
    "steps a worse-conditioned model needs more of; *x linear*: the time per" \
    "control point against that at 1 000."
  echo
  echo "| hinge | control points | unknowns | half band | quantities | wall ms | MB | steps (rejected) | factorisations | solve ms per factorisation | x linear |"
  echo "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|"
  for h in two-flexure-cross leaf circular; do
    q=4
    [ "$h" = circular ] && q=6
    for quant in torque six; do
      base=
      for n in 250 1000 4000 10000; do
        f=$work/$h-$n-$quant.yaml
        list=torque
        [ "$quant" = six ] && list=$six
        cat >"$f" <<EOF
flexzoo: 1
defaults:
  discretization: {control_points: $n, degree: 5, quadrature: $q, knots: graded}
  drive: {from: 0, to: 2}
  output: {every: 1, quantities: [$list], formats: [csv], plots: false}
cases:
  - name: c
    hinge: {plugin: $h}
EOF
        set -- $("$bench" process "$runs" "$flexzoo" run -q "$f" -o "$work/o")
        wall=$1 rss=$4
        j=$work/o/c.json
        unk=$(json dofs "$j")
        nc=$(json constraints "$j")
        bw=$(json kkt_half_bandwidth "$j")
        st=$(json steps "$j")
        rj=$(json rejected_steps "$j")
        fa=$(json factorizations "$j")
        so=$(sed -n 's/.*"wall_time_s": {"build": [0-9.e+-]*, "solve": \([0-9.e+-]*\).*/\1/p' "$j")
        per=$(awk -v s="$so" -v f="$fa" 'BEGIN { printf "%.3f", 1e3 * s / f }')
        [ "$n" = 1000 ] && base=$per
        lin=
        [ -n "$base" ] && lin=$(awk -v p="$per" -v b="$base" -v n="$n" \
          'BEGIN { printf "%.2f", (p / n) / (b / 1000) }')
        echo "| $h | $n | $((unk + nc)) | $bw | $quant | $wall | $rss | $st ($rj) | $fa | $per | $lin |"
      done
    done
  done
} >"$out/size.md"
cat "$out/size.md"
