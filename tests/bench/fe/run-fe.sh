#!/bin/sh
# flexzoo's models against 2-D plane-stress finite elements of the hinge
# (issue 19): CalculiX on structured CPE8 meshes (hinge2d.c), each geometry
# with rigid bodies and as one piece (bodies of the hinge's material), at
# mesh refinements 2 and 4 (their difference is the FE's own error), and
# flexzoo itself on the same geometry in four model settings.
#
#   run-fe.sh RESULTS_DIR        (make bench-fe; about 40 minutes with
#                                run-fe-zoo.sh, which it runs last)
#
# The crosses and the trapezoid (last tables): rigid bodies and one piece,
# the leaves meeting the faces at 15 to 60 deg.
#
# Then the depth: the same 2-D meshes (refinement 1) extruded into C3D20
# bricks (HINGE2D_DEPTH, symmetric about the mid-plane) at depths 0.3 to
# 100 mm, their stiffness per unit depth over the plane-stress mesh's,
# against flexzoo's section: auto over plane_stress (RESULTS_DIR/fe-3d.csv,
# the second table of fe.md).
#
# Last, large rotation: body 2 turned by 30 deg with NLGEOM (finite
# strain) on the 3-D mesh one brick deep (1 mm; refinement 2), its torque
# over the same mesh's k theta applied to the 2-D stiffness of refinement
# 4 (the 3-D mesh one brick deep is 0.4 % stiffer than plane stress),
# against flexzoo's T(30 deg) with notch: elasticity and the junctions of
# the FE's bodies (fe-large.csv, the third table).
#
# Writes RESULTS_DIR/fe.csv (hinge2d's lines), RESULTS_DIR/fe-flexzoo.csv
# (geometry, then k at 0 deg for each model setting, N mm/rad) and
# RESULTS_DIR/fe.md, the table of RESULTS.md "Issue 19". E = 20000 MPa,
# nu = 0.3, depth 1 mm. Environment: HINGE2D, FLEXZOO (the programs), CCX.
: "${HINGE2D:?HINGE2D not set (make bench-fe)}"
: "${FLEXZOO:?FLEXZOO not set (make bench-fe)}"
out=${1:?usage: run-fe.sh RESULTS_DIR}
mkdir -p "$out/fe" || exit 1
command -v "${CCX:-ccx}" >/dev/null 2>&1 || {
  echo "run-fe.sh: no ccx (Debian: calculix-ccx); nothing measured" >"$out/fe.md"
  cat "$out/fe.md"
  exit 0
}
csv=$out/fe.csv
fzcsv=$out/fe-flexzoo.csv
: >"$csv"
: >"$fzcsv"

. "$(dirname "$0")/fe-lib.sh"

# flexzoo GEOMETRY PLUGIN PARAMS T: k(0) in the four model settings, then
# the largest stress over 6 M / (d t^2) with notch: elasticity (the neck's
# or flat's thickness T).
flexzoo() {
  geo=$1 plugin=$2 params=$3 tneck=$4
  {
    case_entry paper $plugin "$params" "$PAPER"
    case_entry notch $plugin "$params" \
      "notch: elasticity, junctions: rigid, section: plane_stress"
    case_entry junctions $plugin "$params" \
      "notch: beam, junctions: elastic, section: plane_stress"
    case_entry both $plugin "$params" \
      "notch: elasticity, junctions: elastic, section: plane_stress"
  } | scene_run 1 0.01 0.01 "torque, stiffness, stress" || exit 1
  line=$geo
  for c in paper notch junctions both; do
    line="$line,$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i }
      NR == 2 { print $col["stiffness_Nmm_per_rad"] }' "$out/fe/run/$c.csv")"
  done
  kt=$(awk -F, -v t="$tneck" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i }
    NR == 3 { T = $col["torque_Nmm"]; if (T < 0) T = -T
              printf "%.6f", $col["stress_max_MPa"] / (6 * T / (t * t)) }' \
    "$out/fe/run/notch.csv")
  echo "$line,$kt" >>"$fzcsv"
}
# fe KIND ARGS...: both body models at refinements 2 and 4
fe() {
  for bodies in rigid elastic; do
    for r in 2 4; do
      HINGE2D_DIR=$out/fe "$HINGE2D" "$@" $bodies $r 0.3 >>"$csv" || exit 1
    done
  done
}
for t in 0.4 1 2 3.5 5 10; do # t/R 0.04 .. 1
  fe circular 10 $t
  flexzoo "circular R 10 t $t" circular "gap: 20, tmin: $t" $t
done
for abt in "10 5 0.5" "10 5 2" "10 20 0.5" "10 20 1.5" "10 20 5" \
  "10 40 0.75" "20 5 1"; do # t/rho 0.025 .. 1
  set -- $abt
  fe elliptical $1 $2 $3
  flexzoo "elliptical a $1 b $2 t $3" elliptical \
    "$(awk -v a=$1 -v b=$2 -v t=$3 'BEGIN { printf "gap: %g, tmin: %g, ratio: %.10g", 2 * a, t, b / a }')" $3
done
for ltr in "20 0.5 5" "20 1 5" "20 2.5 5" "20 1 2" "20 5 5"; do # t/r 0.1 .. 1
  set -- $ltr
  fe fillet $1 $2 $3
  flexzoo "fillet L $1 t $2 r $3" filleted-leaf "gap: $1, thickness: $2, fillet: $3" $2
done
for lth in "20 1 5" "20 1 11" "10 1 11" "10 2 12"; do # t/rho 0.04 .. 0.8,
  set -- $lth                                        # not calibrated on
  fe parabolic $1 $2 $3
  flexzoo "parabolic L $1 t $2 H $3" parabolic "gap: $1, neck: $2, blank: $3" $2
done
for lth in "20 1 5" "10 1 5" "20 1 11" "20 2 12"; do # t/rho 0.12 .. 0.7,
  set -- $lth                                         # a zoo plugin's law
  fe hyperbolic $1 $2 $3
  flexzoo "hyperbolic L $1 t $2 H $3" hyperbolic "gap: $1, neck: $2, blank: $3" $2
done
for L in 40 20 10 4; do # t/L 0.025 .. 0.25
  fe leaf $L 1
  flexzoo "leaf L $L t 1" leaf "gap: $L, thickness: 1" 1
done

# fe.md: one row per geometry, the finer mesh's numbers.
awk -F, -v fecsv="$csv" '
  function geo(line,   w, n, i, s) { # the words before rigid|elastic
    n = split(line, w, " ")
    s = w[1]
    for (i = 2; w[i] != "rigid" && w[i] != "elastic"; ++i) s = s " " w[i]
    return s
  }
  function field(line, name,   w, n, i) {
    n = split(line, w, " ")
    for (i = 1; i < n; ++i) if (w[i] == name) return w[i + 1]
    return ""
  }
  function pc(a, b) { return sprintf("%+.2f %%", 100 * (a / b - 1)) }
  BEGIN {
    while ((getline line < fecsv) > 0) {
      g = geo(line); b = (line ~ / rigid /) ? "rigid" : "elastic"
      k = field(line, "k_fe")
      cb = field(line, "C_blank") # one-piece notches: the blocks bending out
      if (cb != "") k = 1 / (1 / k - cb)
      if (line ~ / refine 4 /) fe[g, b] = k; else coarse[g, b] = k
      if (line ~ / refine 4 / && b == "rigid") kt[g] = field(line, "Kt")
    }
    print "| geometry (mm) | FE k, rigid bodies | FE k, one piece¹ | FE mesh error | paper model vs rigid | notch: elasticity vs rigid | paper model vs one piece | notch: elasticity, junctions: elastic vs one piece |"
    print "|---|---|---|---|---|---|---|---|"
  }
  {
    g = $1; r = fe[g, "rigid"]; e = fe[g, "elastic"]
    m1 = (r - coarse[g, "rigid"]) / r; m2 = (e - coarse[g, "elastic"]) / e
    if (m1 < 0) m1 = -m1
    if (m2 < 0) m2 = -m2
    printf "| %s | %.6g | %.6g | %.0e | %s | %s | %s | %s |\n", g, r, e,
      (m1 > m2 ? m1 : m2), pc($2, r), pc($3, r), pc($2, e), pc($5, e)
    if (kt[g] != "") { ++nk; kg[nk] = g; kf[nk] = kt[g]; kz[nk] = $6 }
  }
  END {
    print ""
    print "¹ Notches and fillets: blocks of the blank'"'"'s height H, a gap W long, each side; their own bending as beams, 2 × 12 W / (E d H³) (exact under a pure moment), is taken out of the FE compliance: it is the bodies'"'"', not the hinge'"'"'s. Leaves: blocks a gap wide and high, nothing taken out."
    print ""
    print "| geometry (mm) | FE Kt (rigid bodies) | notch: elasticity | error |"
    print "|---|---|---|---|"
    for (i = 1; i <= nk; ++i)
      printf "| %s | %.4f | %.4f | %s |\n", kg[i], kf[i], kz[i], pc(kz[i], kf[i])
  }' "$fzcsv" >"$out/fe.md"

# 3-D: k(b) / k(plane stress), FE and flexzoo's section: auto.
fe3d=$out/fe-3d.csv
: >"$fe3d"
depth3d() { # depth3d NAME PLUGIN PARAMS KIND ARGS...
  name=$1 plugin=$2 params=$3
  shift 3
  ps=$(HINGE2D_DIR=$out/fe "$HINGE2D" "$@" rigid 1 0.3 | kfe) || exit 1
  for b in 0.3 1 3 10 30 100; do
    k3=$(HINGE2D_DIR=$out/fe HINGE2D_DEPTH=$b "$HINGE2D" "$@" rigid 1 0.3 | kfe) ||
      exit 1
    {
      case_entry plane_stress $plugin "$params" "$PAPER"
      case_entry auto $plugin "$params" \
        "notch: beam, junctions: rigid, section: auto"
    } | scene_run $b 0.01 0.01 stiffness || exit 1
    kps=$(sed -n 2p "$out/fe/run/plane_stress.csv" | cut -d, -f2)
    kau=$(sed -n 2p "$out/fe/run/auto.csv" | cut -d, -f2)
    echo "$name,$b,$(awk -v a=$k3 -v b=$ps 'BEGIN { print a / b }'),$(awk -v a=$kau -v b=$kps 'BEGIN { print a / b }')" >>"$fe3d"
  done
}
depth3d "circular R 10 t 0.4" circular "gap: 20, tmin: 0.4" circular 10 0.4
depth3d "circular R 10 t 1" circular "gap: 20, tmin: 1" circular 10 1
depth3d "circular R 10 t 4" circular "gap: 20, tmin: 4" circular 10 4
depth3d "elliptical a 10 b 20 t 1" elliptical "gap: 20, tmin: 1, ratio: 2" \
  elliptical 10 20 1
depth3d "leaf L 20 t 1" leaf "gap: 20, thickness: 1" leaf 20 1
# the seed crosses (rigid bodies: the leaves clamped at the vertical faces)
depth3d "cross G 20 t 1" two-flexure-cross "gap: 20, thickness: 1" cross 20 1
depth3d "solid-cross G 20 t 1" solid-cross "gap: 20, thickness: 1" \
  solid-cross 20 1
# zoo plugins: a law of its own, three leaves, a curved leaf
depth3d "hyperbolic L 20 t 1 H 5" hyperbolic "gap: 20, neck: 1, blank: 5" \
  hyperbolic 20 1 5
depth3d "three-leaf L 20 t 1 angle 60" three-leaf \
  "length: 20, thickness: 1, angle: 60" three-leaf 20 1 60
depth3d "arc-leaf G 20 t 1 sweep 90" arc-leaf \
  "gap: 20, thickness: 1, sweep: 90" arc-leaf 20 1 90
depth3d "arc-leaf G 20 t 1 sweep 180" arc-leaf \
  "gap: 20, thickness: 1, sweep: 180" arc-leaf 20 1 180
{
  echo ""
  echo "| geometry (mm) | depth, mm | 3-D FE: k / k(plane stress) | section: auto | error |"
  echo "|---|---|---|---|---|"
  awk -F, '{ printf "| %s | %g | %.5f | %.5f | %+.2f %% |\n", $1, $2, $3, $4, 100 * ($4 / $3 - 1) }' "$fe3d"
} >>"$out/fe.md"

# Large rotation.
large=$out/fe-large.csv
: >"$large"
rotation() { # rotation NAME PLUGIN PARAMS KIND ARGS...
  name=$1 plugin=$2 params=$3
  shift 3
  for bodies in rigid elastic; do
    k3=$(HINGE2D_DIR=$out/fe HINGE2D_DEPTH=1 HINGE2D_LAYERS=1 "$HINGE2D" "$@" \
      $bodies 2 0.3 | kfe) || exit 1
    t3=$(HINGE2D_DIR=$out/fe HINGE2D_DEPTH=1 HINGE2D_LAYERS=1 \
      HINGE2D_THETA_DEG=30 "$HINGE2D" "$@" $bodies 2 0.3 |
      awk '{ for (i = 1; i < NF; ++i) if ($i == "T_fe") print $(i + 1) }') ||
      exit 1
    k2=$(grep "^$name $bodies refine 4 " "$csv" | kfe)
    cb=$(grep "^$name $bodies refine 4 " "$csv" |
      awk '{ for (i = 1; i < NF; ++i) if ($i == "C_blank") print $(i + 1) }')
    case_entry large $plugin "$params" \
      "notch: elasticity, junctions: $bodies, section: plane_stress" |
      scene_run 1 30 30 "torque, stiffness" || exit 1
    # a one-piece notch's blocks take T C_blank of the 30 deg: flexzoo's
    # torque where the hinge has turned by the rest (to first order)
    tz=$(sed -n 3p "$out/fe/run/large.csv" |
      awk -F, -v cb="${cb:-0}" '{ print $2 / (1 + $3 * cb) }')
    echo "$name,$bodies,$k3,$t3,$k2,$tz" >>"$large"
  done
}
rotation "circular R 10 t 1" circular "gap: 20, tmin: 1" circular 10 1
rotation "circular R 10 t 2" circular "gap: 20, tmin: 2" circular 10 2
rotation "leaf L 20 t 1" leaf "gap: 20, thickness: 1" leaf 20 1
{
  echo ""
  echo "| geometry (mm) | bodies | FE T(30°) / (k θ) | FE T(30°), N mm | flexzoo T(30°) | error |"
  echo "|---|---|---|---|---|---|"
  awk -F, -v th=0.5235987755982988 '{
    r = $4 / ($3 * th); T = $5 * th * r
    printf "| %s | %s | %.5f | %.6g | %.6g | %+.2f %% |\n", $1, $2, r, T, $6, 100 * ($6 / T - 1)
  }' "$large"
} >>"$out/fe.md"
# Crosses: two strips at +-beta between the bodies' vertical faces,
# overlapping without touching (refinement 4), rigid bodies and one piece
# (blocks a gap wide and twice the gap high): the two-flexure cross (45 deg)
# and the cross-spring at other angles, against flexzoo's paper model and
# its oblique elastic junctions (the angles 15, 30, 45 and 60 deg at gap 20
# are oblique_root's calibration, in model.c; gap 50 and 37.5, 52.5 deg at
# gap 30 are not).
# strips_row ANGLE LABEL PLUGIN PARAMS HINGE2D-ARGS...: the FE of two
# oblique strips (HINGE2D_ANGLE, deg: the cross's) with rigid bodies and in
# one piece, and flexzoo's paper model and elastic junctions; one row.
strips_row() {
  angle=$1 label=$2 plugin=$3 params=$4
  shift 4
  kr=$(HINGE2D_ANGLE=$angle HINGE2D_DIR=$out/fe "$HINGE2D" "$@" rigid 4 0.3 |
    kfe) || exit 1
  ke=$(HINGE2D_ANGLE=$angle HINGE2D_DIR=$out/fe "$HINGE2D" "$@" elastic 4 \
    0.3 | kfe) || exit 1
  set -- $(k_pair $plugin "$params")
  [ $# -eq 2 ] || exit 1
  awk -v s="$label" -v r=$kr -v e=$ke -v p=$1 -v z=$2 'BEGIN {
    printf "| %s | %.6g | %.6g | %+.2f %% | %+.2f %% | %+.2f %% |\n",
      s, r, e, 100 * (p / r - 1), 100 * (p / e - 1), 100 * (z / e - 1) }'
}
cross_row() { # cross_row BETA GAP PLUGIN PARAMS
  strips_row $1 "$1° | gap $2, t 1" $3 "$4" cross $2 1
}
{
  echo ""
  echo "| cross, β | geometry (mm) | FE k, rigid bodies | FE k, one piece | paper model vs rigid | paper model vs one piece | junctions: elastic vs one piece |"
  echo "|---|---|---|---|---|---|---|"
  cross_row 45 20 two-flexure-cross "gap: 20, thickness: 1"
  cross_row 45 50 two-flexure-cross "gap: 50, thickness: 1"
  for b in 15 30 60; do
    cross_row $b 20 cross-spring \
      "gap: 20, thickness: 1, crossing: 0.5, angle: $((2 * b))"
  done
  cross_row 37.5 30 cross-spring "gap: 30, thickness: 1, crossing: 0.5, angle: 75"
  cross_row 52.5 30 cross-spring "gap: 30, thickness: 1, crossing: 0.5, angle: 105"
} >>"$out/fe.md"
# The trapezoid (a four-bar of two leaves that do not cross, meeting the
# faces at 16.7 and 14 deg): rigid bodies and one piece.
{
  echo ""
  echo "| trapezoid (mm) | FE k, rigid bodies | FE k, one piece | paper model vs rigid | paper model vs one piece | junctions: elastic vs one piece |"
  echo "|---|---|---|---|---|---|"
  for gtw in "20 1 20 8" "40 1 30 10" "20 0.5 20 8"; do
    set -- $gtw
    strips_row 0 "gap $1, t $2, base $3, top $4" trapezoid \
      "gap: $1, thickness: $2, base: $3, top: $4" trapezoid $1 $2 $3 $4
  done
} >>"$out/fe.md"
cat "$out/fe.md"
# The zoo's other hinges and the welded crossings: their own tables.
sh "$(dirname "$0")/run-fe-zoo.sh" "$out"
