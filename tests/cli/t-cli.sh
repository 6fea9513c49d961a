#!/bin/sh
# Golden tests of the real flexzoo binary: usage and exit codes, list and
# describe, check of the shipped scenarios, FILE:LINE:COL: errors of bad
# scenarios, and runs whose CSV/JSON output is compared with the design
# (DESIGN.md section 4) and with the exact pure-moment solution of the leaf
# (DESIGN.md section 1). Prints TAP. Run through make check (needs
# FZ_TOP_SRCDIR, FZ_TOP_BUILDDIR and FLEXZOO_PLUGIN_PATH).

: "${FZ_TOP_SRCDIR:?FZ_TOP_SRCDIR not set (run through make check)}"
: "${FZ_TOP_BUILDDIR:?FZ_TOP_BUILDDIR not set (run through make check)}"
: "${FLEXZOO_PLUGIN_PATH:?FLEXZOO_PLUGIN_PATH not set (run through make check)}"
flexzoo=$FZ_TOP_BUILDDIR/flexzoo
scenarios=$FZ_TOP_SRCDIR/share/scenarios
AWK=${AWK:-awk}

tmp=$FZ_TOP_BUILDDIR/tests/cli/t-cli.tmp.$$
[ -x "$flexzoo" ] || { echo "Bail out! $flexzoo not built"; exit 1; }

. "$FZ_TOP_SRCDIR/tests/tap.sh"
tap_tmpdir "$tmp"

# fz OUT ARGS...: run flexzoo, stdout in OUT.out, stderr in OUT.err, exit
# status in $rc.
fz() {
  out=$1
  shift
  "$flexzoo" "$@" >"$tmp/$out.out" 2>"$tmp/$out.err" </dev/null
  rc=$?
}

# at FILE LINE COLS...: the first line of stderr ($tmp/$out.err) starts
# with FILE:LINE:COL: for one of COLS; '*' for LINE or COL means any.
at() {
  file=$1
  line=$2
  shift 2
  first=$(sed -n 1p "$tmp/$out.err")
  for col in "$@"; do
    case $line:$col in
    '*:*') case $first in "$file:"[0-9]*:[0-9]*": "?*) return 0 ;; esac ;;
    *':*') case $first in "$file:$line:"[0-9]*": "?*) return 0 ;; esac ;;
    *) case $first in "$file:$line:$col: "?*) return 0 ;; esac ;;
    esac
  done
  return 1
}

# scene NAME: write $tmp/NAME.yaml from stdin.
scene() { cat >"$tmp/$1.yaml"; }

echo "1..57"

# ---------------------------------------------------------------- usage ---
fz help --help
[ $rc -eq 0 ] &&
  grep -w list "$tmp/help.out" >/dev/null &&
  grep -w describe "$tmp/help.out" >/dev/null &&
  grep -w check "$tmp/help.out" >/dev/null &&
  grep -w run "$tmp/help.out" >/dev/null
ok $? "flexzoo --help exits 0 and names list, describe, check, run (exit $rc)"

fz version --version
[ $rc -eq 0 ] && grep flexzoo "$tmp/version.out" >/dev/null
ok $? "flexzoo --version exits 0 and prints the version (exit $rc)"
[ $rc -eq 0 ] || diag "$tmp/version.out" "$tmp/version.err"

usage() { # usage DESCRIPTION ARGS...
  desc=$1
  shift
  fz usage "$@"
  [ $rc -eq 2 ] && [ -s "$tmp/usage.err" ]
  ok $? "$desc: exit 2 with a message on stderr (exit $rc)"
  diag "$tmp/usage.err"
}
usage "no command"
usage "unknown command 'frobnicate'" frobnicate
usage "unknown option --no-such-option" --no-such-option list
usage "run without a scenario file" run
usage "describe without a hinge name" describe

# ------------------------------------------------------------------ list ---
fz list list
sort -u >"$tmp/seeds" <<'EOF'
arc-leaf
butterfly
circular
cross-spring
elliptical
filleted-leaf
hyperbolic
leaf
parabolic
solid-cross
three-leaf
trapezoid
two-flexure-cross
EOF
$AWK 'NF { print $1 }' "$tmp/list.out" | sort >"$tmp/names"
lines=$($AWK 'NF' "$tmp/list.out" | wc -l)
files_ok=0
while read -r name; do
  # Each line ends with the plugin's file in brackets; the file exists.
  f=$($AWK -v n="$name" '$1 == n && match($0, /\[[^]]*\]$/) {
        print substr($0, RSTART + 1, RLENGTH - 2) }' "$tmp/list.out")
  if [ -z "$f" ] || [ ! -f "$f" ]; then
    say "no existing file listed for $name: '$f'"
    files_ok=1
  fi
done <"$tmp/seeds"
[ $rc -eq 0 ] && [ "$lines" -eq 13 ] && cmp -s "$tmp/seeds" "$tmp/names" &&
  [ $files_ok -eq 0 ]
ok $? "flexzoo list exits 0 and lists exactly the shipped plugins (the paper's five and eight more), each with its file"
diag "$tmp/list.out" "$tmp/list.err"

# No plugins anywhere: an empty FLEXZOO_PLUGIN_PATH directory, and the
# installed directory must not exist (or hold no plugin) for the test to mean
# anything.
mkdir -p "$tmp/empty"
instdir=$(pkg-config --variable=plugindir "$FZ_TOP_BUILDDIR/flexzoo.pc" 2>/dev/null)
if [ -n "$instdir" ] && [ -d "$instdir" ] &&
  ls "$instdir" | grep -E '\.(la|so)$' >/dev/null; then
  skip "plugins are installed in $instdir" \
    "flexzoo list without plugins: exit 1 and 'no plugins found'"
else
  # (not through fz: an assignment before a function call may persist)
  out=noplug
  FLEXZOO_PLUGIN_PATH=$tmp/empty "$flexzoo" list >"$tmp/noplug.out" \
    2>"$tmp/noplug.err" </dev/null
  rc=$?
  [ $rc -eq 1 ] && grep -i 'no .*plugins* .*found' "$tmp/noplug.err" >/dev/null
  ok $? "flexzoo list without plugins: exit 1 and a message saying none were found (exit $rc)"
  diag "$tmp/noplug.out" "$tmp/noplug.err"
fi

# -------------------------------------------------------------- describe ---
fz desc describe elliptical
[ $rc -eq 0 ] &&
  grep -E '^ *ratio +default +2 +[^ ]+ +range +\[[^],]+, *[^]]+\]' \
    "$tmp/desc.out" >/dev/null
r=$?
ok $r "flexzoo describe elliptical: parameter ratio, default 2, its unit and range (exit $rc)"
[ $r -eq 0 ] || diag "$tmp/desc.out" "$tmp/desc.err"

tr '\n' ' ' <"$tmp/desc.out" | tr -s ' ' | grep -i "eq\. 8 is garbled" >/dev/null
ok $? "flexzoo describe elliptical: the note on the paper's garbled eq. 8"

fz nosuch describe nosuch
[ $rc -eq 1 ] && [ -s "$tmp/nosuch.err" ]
ok $? "flexzoo describe nosuch: exit 1 with a message (exit $rc)"
diag "$tmp/nosuch.err"

# ----------------------------------------------------------------- check ---
for s in paper reference converged zoo; do
  fz check-$s check "$scenarios/$s.yaml"
  ok $rc "flexzoo check share/scenarios/$s.yaml exits 0 (exit $rc)"
  [ $rc -eq 0 ] || diag "$tmp/check-$s.err"
done

# ------------------------------------------------------- scenario errors ---
# bad NAME DESCRIPTION LINE COLS...: check fails with exit 1 and
# NAME.yaml:LINE:COL: (COL one of COLS). Leaves the stderr in $tmp/NAME.err.
bad() {
  name=$1 desc=$2 line=$3
  shift 3
  fz "$name" check "$tmp/$name.yaml"
  [ $rc -eq 1 ] && at "$tmp/$name.yaml" "$line" "$@"
}

scene typo <<'EOF'
flexzoo: 1
defaults:
  discretization:
    contol_points: 6
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
bad typo "" 4 5
ok $? "misspelt key contol_points: exit 1 at FILE:4:5: (exit $rc)"
diag "$tmp/typo.err"

scene plugin <<'EOF'
flexzoo: 1
cases:
  - name: a
    hinge: {plugin: nosuchhinge}
EOF
bad plugin "" 4 21 && grep nosuchhinge "$tmp/plugin.err" >/dev/null
ok $? "unknown plugin: exit 1 at the plugin: value FILE:4:21: (exit $rc)"
diag "$tmp/plugin.err"

scene param <<'EOF'
flexzoo: 1
cases:
  - name: a
    hinge: {plugin: leaf, params: {thikness: 2}}
EOF
bad param "" 4 36 && grep thikness "$tmp/param.err" >/dev/null &&
  grep -w gap "$tmp/param.err" >/dev/null &&
  grep -w thickness "$tmp/param.err" >/dev/null
ok $? "unknown hinge parameter thikness: exit 1 at FILE:4:36:, names it and lists gap, thickness (exit $rc)"
diag "$tmp/param.err"

scene negative <<'EOF'
flexzoo: 1
cases:
  - name: a
    hinge: {plugin: leaf, params: {thickness: -1}}
EOF
bad negative "" 4 36 47 && grep -w thickness "$tmp/negative.err" >/dev/null &&
  grep -i range "$tmp/negative.err" >/dev/null
ok $? "leaf thickness -1: exit 1 at FILE:4:36: (key) or :47: (value), names the range (exit $rc)"
diag "$tmp/negative.err"

# The plugin's own check (thickness against the gap).
scene thick <<'EOF'
flexzoo: 1
cases:
  - name: a
    hinge: {plugin: leaf, params: {thickness: 150}}
EOF
bad thick "" '*' '*'
r=$?
[ $r -eq 0 ] && grep -w thickness "$tmp/thick.err" >/dev/null &&
  grep -w gap "$tmp/thick.err" >/dev/null
ok $? "leaf thickness 150 > gap 100: exit 1, FILE:LINE:COL: and a message naming thickness and gap (exit $rc)"
diag "$tmp/thick.err"
# The error is in the hinge's parameters: line 4, not the case's first line.
at "$tmp/thick.yaml" 4 '*'
ok $? "leaf thickness 150 > gap 100: the error points at the hinge parameters (line 4)"
diag "$tmp/thick.err"

scene degree <<'EOF'
flexzoo: 1
cases:
  - name: a
    hinge: {plugin: leaf}
    discretization: {control_points: 5, degree: 6}
EOF
bad degree "" 5 22 38 41 49
ok $? "degree 6 with control_points 5: exit 1 at FILE:5:COL: on control_points or degree (exit $rc)"
diag "$tmp/degree.err"

scene still <<'EOF'
flexzoo: 1
cases:
  - name: a
    hinge: {plugin: leaf}
    drive: {from: 10, to: 10}
EOF
bad still "" 5 13 19 23 27
ok $? "drive from 10 to 10: exit 1 at FILE:5:COL: on from or to (exit $rc)"
diag "$tmp/still.err"

# The dynamic solver has no stiffness (a quasi-static quantity) and the
# default quantities ask for it: check (validate only) and run must both
# refuse the scene, pointing at solver.kind, with a clear message.
scene dynamic <<'EOF'
flexzoo: 1
cases:
  - name: dyn
    hinge: {plugin: leaf}
    solver: {kind: dynamic}
EOF
bad dynamic "" 5 14 20 && grep -i dynamic "$tmp/dynamic.err" >/dev/null
ok $? "check: solver kind dynamic: exit 1 at FILE:5:COL: on solver.kind (exit $rc)"
diag "$tmp/dynamic.out" "$tmp/dynamic.err"

fz dynrun run "$tmp/dynamic.yaml" -o "$tmp/dynout"
[ $rc -eq 1 ] && grep -i 'stiffness is a quasi-static' "$tmp/dynrun.err" >/dev/null &&
  [ ! -e "$tmp/dynout/dyn.csv" ]
ok $? "run: dynamic with stiffness: exit 1 (not a crash), says stiffness is quasi-static, no CSV (exit $rc)"
diag "$tmp/dynrun.err"
out=dynrun
at "$tmp/dynamic.yaml" 5 14 20
ok $? "run: solver kind dynamic: the error points at solver.kind (FILE:5:14: or :20:)"
diag "$tmp/dynrun.err"

scene unsafe <<'EOF'
flexzoo: 1
cases:
  - name: ../evil
    hinge: {plugin: leaf}
EOF
bad unsafe "" 3 11
ok $? "case name ../evil: check exits 1 at FILE:3:11: (exit $rc)"
diag "$tmp/unsafe.err"

mkdir -p "$tmp/jail"
fz unsaferun run "$tmp/unsafe.yaml" -o "$tmp/jail/out"
found=$(find "$tmp" -name 'evil*')
[ $rc -eq 1 ] && [ -z "$found" ]
ok $? "case name ../evil: run exits 1 and writes no file outside the output dir (exit $rc)"
diag "$tmp/unsaferun.err"
[ -z "$found" ] || say "written: $found"

# ------------------------------------------------------------------- run ---
scene leaf <<'EOF'
flexzoo: 1
defaults:
  drive: {from: 0, to: 90}
  # Converged (the paper's 6 control points are too stiff: 2.1 % strain at
  # 90 deg, which is warned about, and this run must be silent).
  discretization: {control_points: 16, degree: 5, quadrature: 4}
  output: {every: 10, quantities: [torque], formats: [csv, json]}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz run1 run "$tmp/leaf.yaml" -o "$tmp/r1"
csv=$tmp/r1/leaf.csv
[ $rc -eq 0 ] && [ -f "$csv" ] && [ "$(sed -n 1p "$csv")" = "theta_deg,torque_Nmm" ]
ok $? "run leaf [torque]: exit 0, leaf.csv header exactly theta_deg,torque_Nmm (exit $rc)"
diag "$tmp/run1.err"

[ -f "$csv" ] && $AWK -F, '
  NR == 1 { next }
  { k = NR - 2
    if (NF != 2 || $1 + 0 != 10 * k) bad = 1
    if (k == 0 && $2 + 0 != 0) bad = 1
    if (k > 0 && !($2 + 0 > prev)) bad = 1
    prev = $2 + 0 }
  END { exit (bad || NR != 11) }' "$csv"
ok $? "run leaf: rows 0, 10, ..., 90 deg; torque 0 at 0, then positive and increasing"
[ -f "$csv" ] && sed 's/^/# /' "$csv"

[ -f "$tmp/r1/leaf.json" ] &&
  grep -E '"path_derivative_order": *0([^0-9]|$)' "$tmp/r1/leaf.json" >/dev/null
ok $? "run leaf: leaf.json exists and records \"path_derivative_order\": 0"

# stderr is a file here, not a terminal: a successful run says nothing.
[ $rc -eq 0 ] && [ ! -s "$tmp/run1.err" ] && [ ! -s "$tmp/run1.out" ]
ok $? "run with stderr not a terminal is silent on success (no stdout, no stderr)"
diag "$tmp/run1.out" "$tmp/run1.err"

# All quantities, same scene otherwise.
scene all <<'EOF'
flexzoo: 1
defaults:
  drive: {from: 0, to: 90}
  discretization: {control_points: 16, degree: 5, quadrature: 4}
  output:
    every: 10
    quantities: [torque, stiffness, fixed_centrode, moving_centrode,
                 icr_distance, inflection, reference_point]
    formats: [csv, json]
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz all run "$tmp/all.yaml" -o "$tmp/all"
csv=$tmp/all/leaf.csv
hdr=theta_deg,torque_Nmm,stiffness_Nmm_per_rad,c1x_mm,c1y_mm,c2x_mm,c2y_mm,icr_distance_mm,inflection_diameter_mm,inflection_cx_mm,inflection_cy_mm,refx_mm,refy_mm
[ $rc -eq 0 ] && [ -f "$csv" ] && [ "$(sed -n 1p "$csv")" = "$hdr" ]
ok $? "run leaf, every quantity: exit 0, header exactly in the DESIGN.md order (exit $rc)"
[ -f "$csv" ] && sed -n '1s/^/# /p' "$csv"
diag "$tmp/all.err"

[ -f "$csv" ] && $AWK -F, '
  NR == 1 { next }
  { if (NF != 13) bad = 1
    for (i = 1; i <= NF; ++i)
      if ($i !~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/) {
        print "# row " NR ", field " i ": " $i; bad = 1 } }
  END { exit (bad || NR != 11) }' "$csv"
ok $? "run leaf, every quantity: 10 rows of 13 finite numbers (no nan/inf)"

# The quantities asked for must not change the equilibrium path: the torque
# column equals that of the torque-only run (the design: never silent
# garbage, whatever the output asks for).
[ -f "$csv" ] && [ -f "$tmp/r1/leaf.csv" ] &&
  $AWK -F, 'FNR == 1 { next }
    NR == FNR { t[$1] = $2; next }
    { d = $2 - t[$1]; if (d < 0) d = -d
      s = t[$1] < 0 ? -t[$1] : t[$1]
      if (!($1 in t) || d > 1e-6 * s + 1e-9) {
        print "# theta " $1 ": torque " $2 ", torque-only run " t[$1]; bad = 1 }
      if (FNR > 2 && !($2 + 0 > prev)) {
        print "# theta " $1 ": torque " $2 " not above the previous " prev; bad = 1 }
      prev = $2 + 0 }
    END { exit bad }' "$tmp/r1/leaf.csv" "$csv"
ok $? "run leaf, every quantity: torques increase and equal those of the torque-only run (1e-6)"

scene negdrive <<'EOF'
flexzoo: 1
defaults:
  drive: {from: 0, to: -30}
  output: {every: 10, quantities: [torque]}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz neg run "$tmp/negdrive.yaml" -o "$tmp/neg"
[ $rc -eq 0 ] && [ -f "$tmp/neg/leaf.csv" ] && $AWK -F, '
  NR == 1 { next }
  { k = NR - 2
    if ($1 + 0 != -10 * k) bad = 1
    if (k == 0 && $2 + 0 != 0) bad = 1
    if (k > 0 && !($2 + 0 < 0)) bad = 1 }
  END { exit (bad || NR != 5) }' "$tmp/neg/leaf.csv"
ok $? "run with drive 0 to -30: rows 0, -10, -20, -30 with negative torques (exit $rc)"
diag "$tmp/neg/leaf.csv" "$tmp/neg.err"

fz nest run "$tmp/leaf.yaml" -o "$tmp/nest/a/b/c"
[ $rc -eq 0 ] && [ -f "$tmp/nest/a/b/c/leaf.csv" ]
ok $? "run -o to a nested new directory creates it (exit $rc)"
diag "$tmp/nest.err"

# --------------------------------------- numbers: the exact leaf answer ---
# Pure end moment on the leaf (E 20000, depth 1, t 2, L 100, A = (50, 0)):
# T = E depth t^3/12 theta / L, k = 400/3, z_B = A + (L/th)(sin th + i(1 - cos th)).
scene exact <<'EOF'
flexzoo: 1
defaults:
  model: {notch: beam, junctions: rigid, section: plane_stress}  # the beam's
  drive: {from: 0, to: 90}
  discretization: {control_points: 12, degree: 5, quadrature: 6, knots: graded}
  output: {every: 10, quantities: [torque, stiffness, reference_point]}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz exact run "$tmp/exact.yaml" -o "$tmp/exact"
csv=$tmp/exact/leaf.csv
[ -f "$csv" ] || say "no $csv (exit $rc)"
diag "$tmp/exact.err"

[ $rc -eq 0 ] && [ -f "$csv" ] && $AWK -F, '
  BEGIN { pi = atan2(0, -1); T = 20000 * 1 * 8 / 12 * (pi / 2) / 100 }
  NR > 1 && $1 + 0 == 90 { seen = 1; e = ($2 - T) / T; if (e < 0) e = -e
    printf "# torque at 90 deg %.15g, exact %.15g, relative error %.3g\n", $2, T, e
    if (!(e <= 1e-8)) bad = 1 }
  END { exit (bad || !seen) }' "$csv"
ok $? "converged leaf: torque at 90 deg = 209.4395102393195 N mm to 1e-8"

[ $rc -eq 0 ] && [ -f "$csv" ] && $AWK -F, '
  BEGIN { k = 400 / 3 }
  NR > 1 { e = ($3 - k) / k; if (e < 0) e = -e
    if (!(e <= 1e-7)) { bad = 1
      printf "# theta %s: stiffness %.15g, relative error %.3g\n", $1, $3, e } }
  END { exit (bad || NR != 11) }' "$csv"
ok $? "converged leaf: stiffness = 133.3333333333 N mm/rad to 1e-7 at every row"

[ $rc -eq 0 ] && [ -f "$csv" ] && $AWK -F, '
  BEGIN { pi = atan2(0, -1); x = 50 + 200 / pi; y = 200 / pi }
  NR > 1 && $1 + 0 == 90 { seen = 1; ex = $4 - x; ey = $5 - y
    if (ex < 0) ex = -ex; if (ey < 0) ey = -ey
    printf "# reference point at 90 deg (%.15g, %.15g), exact (%.15g, %.15g)\n", $4, $5, x, y
    if (!(ex <= 1e-7 && ey <= 1e-7)) bad = 1 }
  END { exit (bad || !seen) }' "$csv"
ok $? "converged leaf: reference point at 90 deg = (50 + 200/pi, 200/pi) to 1e-7 mm"

# A second run replaces the files of the first: a symbolic link put in the
# place of a CSV is replaced, not written through.
cp "$csv" "$tmp/exact-first.csv"
echo untouched >"$tmp/link-target"
rm -f "$csv" && ln -s "$tmp/link-target" "$csv"
fz exact2 run "$tmp/exact.yaml" -o "$tmp/exact"
[ $rc -eq 0 ] && [ ! -L "$csv" ] && cmp -s "$csv" "$tmp/exact-first.csv"
ok $? "rerun into the same directory: exit 0, the CSV written anew, identical (exit $rc)"
[ "$(cat "$tmp/link-target")" = untouched ]
ok $? "rerun: a symbolic link in the CSV's place is replaced, its target untouched"

# --------------------------------------------------- numerical hygiene ---
# Natural frequencies at an unstable equilibrium (the probe plugin's
# parallel leaves, the compressed one buckled twice within the first 1 deg
# step, so the determinant's sign is the same at both ends): reported as
# unstable, its diverging modes at 0 Hz, never GSL's abort (exit 134 once)
# nor an error.
scene unstable <<'EOF2'
flexzoo: 1
defaults:
  discretization: {control_points: 12, degree: 4, quadrature: 5, knots: graded}
  drive: {from: 0, to: 2}
  output: {every: 1, quantities: [torque, frequencies], plots: false}
cases:
  - name: unstable
    hinge: {plugin: parallel-leaves}
EOF2
FLEXZOO_PLUGIN_PATH=$FLEXZOO_PLUGIN_PATH:$FZ_TOP_BUILDDIR/tests/plugin/probe \
  fz unstable run "$tmp/unstable.yaml" -o "$tmp/unstable"
[ $rc -eq 0 ] && grep -q "warning: case 'unstable': the equilibrium at theta = 1 deg is unstable" "$tmp/unstable.err" &&
  [ "$(sed -n 3p "$tmp/unstable/unstable.csv" | cut -d, -f3)" = 0 ]
ok $? "frequencies at an unstable equilibrium: a warning saying where, the diverging mode at 0 Hz (exit $rc)"
diag "$tmp/unstable.err"

# A file that cannot be written whole (the file size limit: write fails
# with EFBIG once SIGXFSZ is ignored) says which file and why.
scene big <<'EOF2'
flexzoo: 1
defaults:
  drive: {from: 0, to: 90}
  output: {every: 0.5, quantities: [torque, reference_point], plots: false}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF2
(trap '' XFSZ; ulimit -f 2 && exec "$flexzoo" run "$tmp/big.yaml" -o "$tmp/big") \
  >"$tmp/big.out" 2>"$tmp/big.err" </dev/null
rc=$?
[ $rc -eq 1 ] && grep -q "writing $tmp/big/leaf.csv: File too large" "$tmp/big.err"
ok $? "a write that fails: exit 1, 'writing FILE: reason' with errno's text (exit $rc)"
diag "$tmp/big.err"
! grep -q "not computed" "$tmp/big.err"
ok $? "a write that fails is not reported as a quantity not computed"

# ------------------------------------------------- stress and the shape ---
# A leaf of another gap: the figures place the bodies where the model does,
# CASE-shape.csv has every beam point and both bodies' edges at every shape
# angle, and the allowable rotation stops the path: 2 L sy / (E t) = 0.2 rad
# = 11.459 deg for L = 10 mm, t = 0.5 mm, E = 20000 MPa and sy = 200 MPa
# over a safety factor of 2 (graded knots: uniform ones lock, 1 % here).
scene design <<'EOF'
flexzoo: 1
cases:
  - name: short
    hinge: {plugin: leaf, params: {gap: 10, thickness: 0.5}}
    material: {yield_strength: 200, safety_factor: 2}
    model: {notch: beam, junctions: rigid, section: plane_stress}
    discretization: {control_points: 16, degree: 5, quadrature: 4, knots: graded}
    drive: {to: 20}
    output: {every: 1, quantities: [torque, fixed_centrode, stress, shape],
             shape_every: 2, shape_points: 11, stop_at_yield: true}
EOF
fz design run "$tmp/design.yaml" -o "$tmp/design"
[ $rc -eq 0 ] && [ ! -s "$tmp/design.err" ]
ok $? "run a design scene (stress, shape, stop at yield): exit 0, silent (exit $rc)"
diag "$tmp/design.err"
j=$tmp/design/short.json
grep -E '"allowable_rotation_deg": 11\.459155[0-9]*,' "$j" >/dev/null &&
  [ "$(tail -n 1 "$tmp/design/short.csv" | cut -d, -f1)" = "$(sed -n 's/.*"allowable_rotation_deg": \([0-9.e+-]*\),.*/\1/p' "$j")" ]
ok $? "allowable_rotation_deg 11.459155 (0.2 rad) in CASE.json and the last CSV row there"
grep -o '"allowable_rotation_deg": [^,]*' "$j" | sed 's/^/# /'
sh=$tmp/design/short-shape.csv
[ "$(sed -n 1p "$sh")" = "theta_deg,beam,s0_mm,x_mm,y_mm,thickness_mm,stress_top_MPa,stress_bottom_MPa,xtop_mm,ytop_mm,xbottom_mm,ybottom_mm" ] &&
  $AWK -F, 'NR > 1 { n[$1]++; if ($2 == "beam") b[$1]++; if ($2 ~ /^body[12]$/) e[$1]++ }
    END { k = 0; for (t in n) { ++k; if (b[t] != 11 || e[t] != 4) bad = 1 }
          exit (bad || k != 7) }' "$sh"
ok $? "CASE-shape.csv: its header, 11 points and 2 x 2 body-edge points at 0, 2, ..., 10 deg and the stop"
cut -d, -f1 "$sh" | uniq | sed 's/^/# /'
grep -q '^edge1 = 95 ' "$tmp/design/plots/fig3-centrodes.gp" &&
  grep -q '^edge2 = 105 ' "$tmp/design/plots/fig3-centrodes.gp"
ok $? "the figures take the bodies' edges from the model (x = 95 and 105 mm), not the paper's"
[ -s "$tmp/design/plots/fig-shape.gp" ] && grep -q 'short-shape.csv' "$tmp/design/plots/fig-shape.gp"
ok $? "fig-shape.gp is written and reads short-shape.csv"

# check reports every error of a file, each at its place, and the cases'
# build errors after them.
scene errors <<'EOF2'
flexzoo: 1
defaults:
  material: {E: -3}
cases:
  - name: a
    hinge: {plugin: leaf}
    drive: {to: abc}
  - name: b
    hinge: {plugin: leaf}
    solver: {tolerance: 5}
EOF2
fz errors check "$tmp/errors.yaml"
[ $rc -eq 1 ] && [ "$(wc -l <"$tmp/errors.err")" -eq 3 ] &&
  grep -q ':3:17: material.E must be > 0' "$tmp/errors.err" &&
  grep -q ':7:17: drive.to must be a number' "$tmp/errors.err" &&
  grep -q ':10:25: solver.tolerance must be in' "$tmp/errors.err"
ok $? "check reports every error of a file (3), not only the first (exit $rc)"
diag "$tmp/errors.err"

# ------------------------------------------------------------- the paper ---
fz paper run "$scenarios/paper.yaml" -o "$tmp/paper"
ncsv=$(ls "$tmp/paper" 2>/dev/null | grep -v -- '-shape\.csv$' | grep -c '\.csv$')
njson=$(ls "$tmp/paper" 2>/dev/null | grep -v '^flexzoo-run\.json$' | grep -c '\.json$')
missing=
for c in circular elliptical leaf solid-cross two-flexure-cross; do
  for v in "$c" "$c-dynamic"; do
    [ -s "$tmp/paper/$v.csv" ] && [ -s "$tmp/paper/$v.json" ] || missing="$missing $v"
  done
done
nshape=$(ls "$tmp/paper" 2>/dev/null | grep -c -- '-shape\.csv$')
[ $rc -eq 0 ] && [ "$ncsv" -eq 10 ] && [ "$njson" -eq 10 ] && [ -z "$missing" ] &&
  [ "$nshape" -eq 10 ] && [ -s "$tmp/paper/index.html" ]
ok $? "run paper.yaml: exit 0, CSV and JSON for the five hinges, static and dynamic, and the report with their shapes (exit $rc, $ncsv csv, $njson json, $nshape shape csv)"
[ -z "$missing" ] || say "missing:$missing"
diag "$tmp/paper.err"

# CASE.json says where it comes from, and null for what does not apply
# (never -1 or 0 standing for "none").
sha=$(sha256sum "$scenarios/paper.yaml" | cut -d' ' -f1)
j=$tmp/paper/leaf.json
jd=$tmp/paper/leaf-dynamic.json
grep -q "^  \"program\": \"flexzoo [0-9][^\"]*\", \"scenario\": {\"path\": \"$scenarios/paper.yaml\", \"sha256\": \"$sha\"}, \"started_utc\": \"20[0-9-]*T[0-9:]*Z\"" "$j" &&
  grep -q "\"sha256\": \"$sha\"" "$jd"
ok $? "CASE.json: the program, the scenario's path and SHA-256, the start time (UTC)"
grep -q '"time_step_s": null, "rho_inf": null' "$j" &&
  grep -q '"mass_t": null, "inertia_t_mm2": null' "$j" &&
  grep -q '"duration_s": null, "profile": null' "$j" &&
  grep -q '"yield_strength_MPa": null' "$j" &&
  grep -q '"max_step_deg": null, "time_step_s": 0.01, "rho_inf": 0.8' "$jd" &&
  grep -q '"mass_t": 1.2e-05, "inertia_t_mm2": 0.02' "$jd" &&
  grep -q '"max_residual": null, "max_newton_update": [0-9]' "$jd" &&
  ! grep -q ': -1[,}]' "$j" "$jd"
ok $? "CASE.json: null where a setting does not apply (static: time step, body-2 mass; dynamic: step length, residual), the values used where it does"

# ---------------------------------------------------------------- verify ---
# Every shipped hinge passes flexzoo verify (its exit status is the check).
vfail=""
for h in $(cat "$tmp/seeds"); do
  fz "verify-$h" verify "$h"
  [ $rc -eq 0 ] && grep -q '^ok   structure: ' "$tmp/verify-$h.out" &&
    grep -q '^ok   linear: ' "$tmp/verify-$h.out" || {
    vfail="$vfail $h"
    diag "$tmp/verify-$h.out" "$tmp/verify-$h.err"
  }
done
[ -z "$vfail" ]
ok $? "flexzoo verify passes every shipped hinge${vfail:+ (failed:$vfail)}"

# A dangling cantilever (a clamp forgotten) builds and runs, and verify
# fails it, naming the loose end (exit 1).
hostile=$FZ_TOP_BUILDDIR/tests/plugin/hostile/.libs
FLEXZOO_PLUGIN_PATH=$hostile "$flexzoo" verify free-dof mode=3 \
  >"$tmp/vd.out" 2>"$tmp/vd.err"
rc=$?
[ $rc -eq 1 ] && grep -q "^FAIL structure: 1 spline end(s) attached to nothing: C's end" "$tmp/vd.out"
ok $? "flexzoo verify fails a spline end attached to nothing, naming it (exit $rc)"
[ $rc -eq 1 ] || diag "$tmp/vd.out" "$tmp/vd.err"

exit $failed
