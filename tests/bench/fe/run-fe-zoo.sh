#!/bin/sh
# The zoo's hinges that run-fe.sh's tables leave out, against 2-D
# plane-stress finite elements (issue 19; hinge2d.c, CalculiX):
#
# 1. Welded crossings: the solid cross (45 deg) and the cross-spring with
#    its leaves joined (30 to 60 deg), the crossing one piece with the
#    leaves, between rigid bodies and one piece with blocks of the same
#    material. Their re-entrant corners make the FE converge slowly (about
#    the 1st power of the element size), so the stiffness is extrapolated
#    from refinements 1, 2 and 4 at the observed rate; the mesh error is
#    refinement 4's distance from it. (From 2, 4 and 8, four times the
#    cost, the extrapolation moves by 5e-5 at gap 20.) The rows at gap 20, t 1 and 30, 45,
#    60 deg are weld_core's calibration (engine/numerics/model.c), the
#    others are not.
# 2. Strips between bodies whose faces the plugins do not model, each end
#    normal to its leaf: three-leaf, arc-leaf and butterfly, rigid bodies
#    (end faces tied) and one piece (each end in a block of the material
#    20 t deep and high, at most the leaf's length, in a layer of its own:
#    the leaves overlap without touching), refinements 2 and 4.
#
#   run-fe-zoo.sh RESULTS_DIR     (part of make bench-fe, about 8 minutes;
#                                  alone: make bench-fe-zoo)
#
# Writes RESULTS_DIR/fe-zoo.csv (hinge2d's lines) and RESULTS_DIR/fe-zoo.md,
# the last two tables of RESULTS.md "Issue 19". E = 20000 MPa, nu = 0.3,
# depth 1 mm. Environment: HINGE2D, FLEXZOO (the programs), CCX.
: "${HINGE2D:?HINGE2D not set (make bench-fe-zoo)}"
: "${FLEXZOO:?FLEXZOO not set (make bench-fe-zoo)}"
out=${1:?usage: run-fe-zoo.sh RESULTS_DIR}
mkdir -p "$out/fe" || exit 1
command -v "${CCX:-ccx}" >/dev/null 2>&1 || {
  echo "run-fe-zoo.sh: no ccx (Debian: calculix-ccx); nothing measured" \
    >"$out/fe-zoo.md"
  exit 0
}
. "$(dirname "$0")/fe-lib.sh"
csv=$out/fe-zoo.csv
: >"$csv"

# extrapolated BODIES HINGE2D-ARGS...: "k_inf error" from refinements 1, 2,
# 4 (Richardson at the observed order; k4 itself, the spread its error,
# if the three do not converge monotonically)
extrapolated() {
  bodies=$1
  shift
  ks=""
  for r in 1 2 4; do
    line=$(HINGE2D_DIR=$out/fe "$HINGE2D" "$@" $bodies $r 0.3) || exit 1
    echo "$line" >>"$csv"
    ks="$ks $(echo "$line" | kfe)"
  done
  echo $ks | awk '{ d1 = $1 - $2; d2 = $2 - $3
    # an order below 0.4 (ratio 1.3) would blow the correction up
    if (d1 * d2 > 0 && d1 / d2 > 1.3) {
      p = log(d1 / d2) / log(2); k = $3 - d2 / (2 ^ p - 1)
      e = ($3 - k) / k
    } else { k = $3; e = ($3 - $1) / $3 } # not monotone: the whole spread
    if (e < 0) e = -e
    printf "%.10g %.1e\n", k, e }'
}

# weld_row BETA LABEL ROLE PLUGIN PARAMS HINGE2D-ARGS...
weld_row() {
  beta=$1 label=$2 role=$3 plugin=$4 params=$5
  shift 5
  HINGE2D_ANGLE=$beta
  export HINGE2D_ANGLE
  set -- $(extrapolated rigid "$@") $(extrapolated elastic "$@") \
    $(k_pair $plugin "$params")
  unset HINGE2D_ANGLE
  [ $# -eq 6 ] || exit 1
  awk -v b="$beta" -v s="$label" -v role="$role" -v r=$1 -v er=$2 -v e=$3 \
    -v ee=$4 -v p=$5 -v z=$6 'BEGIN {
    printf "| %s° | %s | %s | %.6g | %.6g | %.0e | %+.2f %% | %+.2f %% | %+.2f %% |\n",
      b, s, role, r, e, (er > ee ? er : ee), 100 * (p / r - 1),
      100 * (p / e - 1), 100 * (z / e - 1) }'
}

# strips_zoo_row LABEL PLUGIN PARAMS HINGE2D-ARGS...: refinements 2 and 4
strips_zoo_row() {
  label=$1 plugin=$2 params=$3
  shift 3
  for bodies in rigid elastic; do
    for r in 2 4; do
      HINGE2D_DIR=$out/fe "$HINGE2D" "$@" $bodies $r 0.3 >>"$csv" || exit 1
    done
  done
  set -- $(tail -n 4 "$csv" | kfe) $(k_pair $plugin "$params")
  [ $# -eq 6 ] || exit 1
  awk -v s="$label" -v r2=$1 -v r=$2 -v e2=$3 -v e=$4 -v p=$5 -v z=$6 'BEGIN {
    m1 = (r - r2) / r; m2 = (e - e2) / e
    if (m1 < 0) m1 = -m1
    if (m2 < 0) m2 = -m2
    printf "| %s | %.6g | %.6g | %.0e | %+.2f %% | %+.2f %% | %+.2f %% |\n",
      s, r, e, (m1 > m2 ? m1 : m2), 100 * (p / r - 1), 100 * (p / e - 1),
      100 * (z / e - 1) }'
}

{
  echo "| crossing, β | geometry (mm) | | FE k, rigid bodies | FE k, one piece | FE mesh error | paper model vs rigid | paper model vs one piece | junctions: elastic vs one piece |"
  echo "|---|---|---|---|---|---|---|---|---|"
  weld_row 45 "solid cross, gap 20, t 1" calibration solid-cross \
    "gap: 20, thickness: 1" solid-cross 20 1
  weld_row 45 "solid cross, gap 50, t 1" hold-out solid-cross \
    "gap: 50, thickness: 1" solid-cross 50 1
  weld_row 45 "solid cross, gap 20, t 2" hold-out solid-cross \
    "gap: 20, thickness: 2" solid-cross 20 2
  for bgr in "30 20 calibration" "60 20 calibration" "37.5 30 hold-out" \
    "52.5 30 hold-out"; do
    set -- $bgr
    weld_row $1 "joined cross-spring, gap $2, t 1" $3 cross-spring \
      "gap: $2, thickness: 1, crossing: 0.5, angle: $(awk -v b=$1 'BEGIN { print 2 * b }'), joined: 1" \
      solid-cross $2 1
  done
  echo ""
  echo "| hinge, geometry (mm) | FE k, rigid bodies | FE k, one piece | FE mesh error | paper model vs rigid | paper model vs one piece | junctions: elastic vs one piece |"
  echo "|---|---|---|---|---|---|---|"
  strips_zoo_row "three-leaf, L 20, t 1, 60°" three-leaf \
    "length: 20, thickness: 1, angle: 60" three-leaf 20 1 60
  strips_zoo_row "three-leaf, L 40, t 2, 45°" three-leaf \
    "length: 40, thickness: 2, angle: 45" three-leaf 40 2 45
  strips_zoo_row "arc-leaf, gap 20, t 1, sweep 90°" arc-leaf \
    "gap: 20, thickness: 1, sweep: 90" arc-leaf 20 1 90
  strips_zoo_row "arc-leaf, gap 20, t 1, sweep 180°" arc-leaf \
    "gap: 20, thickness: 1, sweep: 180" arc-leaf 20 1 180
  strips_zoo_row "arc-leaf, gap 20, t 2, sweep −120°" arc-leaf \
    "gap: 20, thickness: 2, sweep: -120" arc-leaf 20 2 -120
  strips_zoo_row "butterfly, hub 10, l 20, 20°/60°, t 1" butterfly \
    "hub: 10, length: 20, angle: 20, frame_angle: 60, thickness: 1" \
    butterfly 10 20 20 60 1
  strips_zoo_row "butterfly, hub 10, l 20, 20°/60°, t 0.5" butterfly \
    "hub: 10, length: 20, angle: 20, frame_angle: 60, thickness: 0.5" \
    butterfly 10 20 20 60 0.5
} >"$out/fe-zoo.md"
cat "$out/fe-zoo.md"
