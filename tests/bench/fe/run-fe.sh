#!/bin/sh
# The beam model against 2-D plane-stress finite elements of the one-piece
# hinge (issue 19): CalculiX on structured CPE8 meshes (hinge2d.c), each
# geometry with rigid bodies and with bodies of the hinge's material, at
# mesh refinements 2 and 4 (the difference is the FE's own error).
#
#   run-fe.sh RESULTS_DIR        (make bench-fe; about 2 minutes)
#
# Writes RESULTS_DIR/fe.csv (shape, bodies, refine, elements, k_fe, k_beam,
# rel) and RESULTS_DIR/fe.md: per geometry the FE stiffness, flexzoo's
# beam model with rigid junctions (the paper's: the exact 1 / int 12 dx /
# (E t^3), which flexzoo meets to 1e-10, tests/exact) and, for the leaves,
# with elastic junctions (EI / (L + 2 x 0.42 t), the same to 1e-9,
# tests/exact/t-fidelity). Environment: HINGE2D (the program), CCX.
: "${HINGE2D:?HINGE2D not set (make bench-fe)}"
out=${1:?usage: run-fe.sh RESULTS_DIR}
mkdir -p "$out/fe" || exit 1
command -v "${CCX:-ccx}" >/dev/null 2>&1 || {
  echo "run-fe.sh: no ccx (Debian: calculix-ccx); nothing measured" >"$out/fe.md"
  cat "$out/fe.md"
  exit 0
}
csv=$out/fe.csv
: >"$csv"
run() { # run ARGS...: both body models at refinements 2 and 4
  for bodies in rigid elastic; do
    for r in 2 4; do
      HINGE2D_DIR=$out/fe "$HINGE2D" "$@" $bodies $r 0.3 >>"$csv" || exit 1
    done
  done
}
for t in 0.4 1 2 5 10; do run circular 10 $t; done   # t/R 0.04 .. 1
for bt in "10 20 1" "10 20 2" "10 20 5" "10 5 2" "20 5 1"; do
  run elliptical $bt                                 # t/rho 0.2 .. 1, 0.1, 0.0125
done
for t in 0.5 1 2.5; do run fillet 20 $t 5; done     # t/r 0.1 .. 0.5
for L in 40 20 10 4; do run leaf $L 1; done         # t/L 0.025 .. 0.25

# fe.md: one row per geometry and bodies, the finer mesh's numbers.
awk '
  $0 ~ / refine 4 / {
    shape = $1; for (i = 2; $i != "rigid" && $i != "elastic"; ++i) shape = shape " " $i
    bodies = $i
    for (j = i; j <= NF; ++j) { if ($j == "k_fe") kfe = $(j + 1); if ($j == "k_beam") kb = $(j + 1) }
    key = shape " " bodies
    row[++n] = key; fe[key] = kfe; beam[key] = kb
    if ($1 == "leaf") { L = $3; t = $5; el[key] = kb * L / (L + 2 * 0.42 * t) }
  }
  $0 ~ / refine 2 / {
    shape = $1; for (i = 2; $i != "rigid" && $i != "elastic"; ++i) shape = shape " " $i
    for (j = i; j <= NF; ++j) if ($j == "k_fe") coarse[shape " " $i] = $(j + 1)
  }
  END {
    print "| geometry (mm) | bodies | FE k, N mm/rad | FE mesh error | beam model, rigid junctions | elastic junctions |"
    print "|---|---|---|---|---|---|"
    for (k = 1; k <= n; ++k) {
      key = row[k]; split(key, w, " "); b = w[length(w)]
      g = key; sub(" " b "$", "", g)
      e = (el[key] != "") ? sprintf("%+.2f %%", 100 * (el[key] / fe[key] - 1)) : "(as rigid)"
      printf "| %s | %s | %.6g | %.1e | %+.2f %% | %s |\n", g, b, fe[key],
        (fe[key] - coarse[key]) / fe[key], 100 * (beam[key] / fe[key] - 1), e
    }
  }' "$csv" >"$out/fe.md"
cat "$out/fe.md"
