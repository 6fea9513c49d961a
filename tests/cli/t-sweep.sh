#!/bin/sh
# Parameter studies through the flexzoo binary (DESIGN.md 6.4): summary.csv
# byte for byte the same for -j 1, -j 2, shards merged and (built with MPI)
# 3 ranks; a failing variant is its own row; --resume after an interrupt
# completes the same summary and refuses another scenario's; per-variant
# files; the study's figure; memory that does not grow with the variants.
# Prints TAP. Run through make check.

: "${FZ_TOP_SRCDIR:?FZ_TOP_SRCDIR not set (run through make check)}"
: "${FZ_TOP_BUILDDIR:?FZ_TOP_BUILDDIR not set (run through make check)}"
: "${FLEXZOO_PLUGIN_PATH:?FLEXZOO_PLUGIN_PATH not set (run through make check)}"
export FLEXZOO_PLUGIN_PATH
flexzoo=$FZ_TOP_BUILDDIR/flexzoo
maxrss=$FZ_TOP_BUILDDIR/tests/cli/maxrss
tmp=$FZ_TOP_BUILDDIR/tests/cli/t-sweep.tmp.$$
[ -x "$flexzoo" ] || { echo "Bail out! $flexzoo not built"; exit 1; }

. "$FZ_TOP_SRCDIR/tests/tap.sh"
tap_tmpdir "$tmp"

fz() { # fz NAME ARGS...: run flexzoo; stderr in $tmp/NAME.err, status in $rc
  log=$1
  shift
  "$flexzoo" "$@" >"$tmp/$log.out" 2>"$tmp/$log.err" </dev/null
  rc=$?
}

# study FILE N-TMIN N-E [EXTRA-OUTPUT]: the circular hinge at the paper's
# settings, a grid of tmin and E.
study() {
  cat >"$1" <<EOS
flexzoo: 1
cases:
  - name: single
    hinge: {plugin: leaf}
    output: {every: 30, quantities: [torque]}
  - name: notch
    hinge: {plugin: circular}
    discretization: {control_points: 6}
    output: {quantities: [torque, stiffness]$4}
    sweep:
      vary:
        hinge.params.tmin: {from: 0.5, to: 3, steps: $2}
        material.E: {from: 1000, to: 100000, steps: $3, scale: log}
EOS
}

study "$tmp/s.yaml" 6 4
fz j1 run -j 1 -o "$tmp/j1" "$tmp/s.yaml"
ok $rc "a study of 24 variants runs with -j 1"
diag "$tmp/j1.err"
rows=$(($(wc -l <"$tmp/j1/notch/summary.csv") - 1))
[ "$rows" -eq 24 ] && [ -s "$tmp/j1/single.csv" ] &&
  ! grep -q ',failed,\|,pending,' "$tmp/j1/notch/summary.csv"
ok $? "summary.csv has 24 rows, all ok, beside the single case's CSV ($rows)"
head -n 1 "$tmp/j1/notch/summary.csv" | grep -q \
  '^variant,status,hinge.params.tmin,material.E,torque_Nmm@start,torque_Nmm@end,torque_Nmm@min,torque_Nmm@max,stiffness_Nmm_per_rad@start,.*,control_points,error_estimate,message$'
ok $? "the summary's header is DESIGN.md 6.4's"

fz j2 run -j 2 -o "$tmp/j2" "$tmp/s.yaml"
cmp -s "$tmp/j1/notch/summary.csv" "$tmp/j2/notch/summary.csv"
ok $? "-j 2 writes the same bytes as -j 1"

fz s0 run --shard 0/2 -o "$tmp/sh" "$tmp/s.yaml" &&
  fz s1 run --shard 1/2 -j 2 -o "$tmp/sh" "$tmp/s.yaml"
ok $rc "two shards run into one directory"
[ -f "$tmp/sh/notch/summary.0-of-2.csv" ] &&
  [ -f "$tmp/sh/notch/summary.1-of-2.csv" ] &&
  [ -f "$tmp/sh/flexzoo-run.0-of-2.json" ] && [ -f "$tmp/sh/single.csv" ]
ok $? "each shard writes its own summary and manifest; shard 0 the single case"
fz merge merge "$tmp/sh"
ok $rc "flexzoo merge joins them"
diag "$tmp/merge.err"
cmp -s "$tmp/j1/notch/summary.csv" "$tmp/sh/notch/summary.csv"
ok $? "the merged summary is byte for byte the -j 1 one"

for k in 0 2; do
  fz t$k run --shard $k/3 -o "$tmp/sh3" "$tmp/s.yaml" || break
done
fz merge3 merge "$tmp/sh3"
[ $rc -eq 1 ] && grep -q 'summary.1-of-3.csv is missing' "$tmp/merge3.err"
ok $? "merge refuses a missing shard, naming it"
diag "$tmp/merge3.err"
fz t1 run --shard 1/3 -o "$tmp/sh3" "$tmp/s.yaml"
fz merge3b merge "$tmp/sh3"
[ $rc -eq 0 ] && cmp -s "$tmp/j1/notch/summary.csv" "$tmp/sh3/notch/summary.csv"
ok $? "three shards merged give the same bytes"

# A failing variant is a row, the others go on; exit status 1.
cat >"$tmp/bad.yaml" <<'EOS'
flexzoo: 1
cases:
  - name: bad
    hinge: {plugin: circular}
    discretization: {control_points: 6}
    output: {quantities: [torque]}
    sweep:
      mode: zip
      vary:
        discretization.control_points: {values: [6, 7, 3, 8, 9]}
        hinge.params.tmin: {from: 1, to: 2, steps: 5}
EOS
fz bad run -o "$tmp/bad" "$tmp/bad.yaml"
[ $rc -eq 1 ] && grep -q '1 of 5 variants failed' "$tmp/bad.err"
ok $? "a study with a failing variant exits 1 and says how many failed"
diag "$tmp/bad.err"
[ "$(grep -c ',ok,' "$tmp/bad/bad/summary.csv")" -eq 4 ] &&
  grep -q '^2,failed,3,1.5,.*bad.yaml:10:9: case .bad.: discretization.control_points (3) must be greater than discretization.degree (3)$' \
    "$tmp/bad/bad/summary.csv"
ok $? "exactly variant 2 failed, with the reason at the sweep's key"

# Interrupted, then resumed: the same summary.
study "$tmp/big.yaml" 150 40
fz full run -q -j 2 -o "$tmp/full" "$tmp/big.yaml"
ok $rc "a study of 6000 variants runs"
"$flexzoo" run -q -j 2 -o "$tmp/cut" "$tmp/big.yaml" >/dev/null 2>"$tmp/cut.err" &
pid=$!
sleep 1
kill -TERM $pid
wait $pid 2>/dev/null
rc=$?
pending=$(grep -c ',pending,' "$tmp/cut/notch/summary.csv" 2>/dev/null)
[ $rc -eq 143 ] && [ "${pending:-0}" -gt 0 ] &&
  grep -q 'interrupted: .* pending; run again with --resume' "$tmp/cut.err"
ok $? "SIGTERM: exit 143, the summary written with ${pending:-no} variants pending"
diag "$tmp/cut.err"
fz resume run -q -j 2 --resume -o "$tmp/cut" "$tmp/big.yaml"
[ $rc -eq 0 ] && cmp -s "$tmp/full/notch/summary.csv" "$tmp/cut/notch/summary.csv"
ok $? "--resume completes the same summary, byte for byte"
diag "$tmp/resume.err"
sed 's/^\(5,ok,\)[^,]*/\19.99/' "$tmp/cut/notch/summary.csv" >"$tmp/x" &&
  mv "$tmp/x" "$tmp/cut/notch/summary.csv"
# Killed outright (SIGKILL: nothing can be written then): the last
# checkpoint (every FLEXZOO_CHECKPOINT_S, a minute by default) resumes.
FLEXZOO_CHECKPOINT_S=0.2 "$flexzoo" run -q -j 2 -o "$tmp/k9" "$tmp/big.yaml" \
  >/dev/null 2>&1 &
pid=$!
sleep 1.5
kill -KILL $pid
wait $pid 2>/dev/null
done9=$(grep -c ',ok,' "$tmp/k9/notch/summary.csv" 2>/dev/null)
pending9=$(grep -c ',pending,' "$tmp/k9/notch/summary.csv" 2>/dev/null)
[ "${done9:-0}" -gt 0 ] && [ "${pending9:-0}" -gt 0 ]
ok $? "SIGKILL: the last checkpoint's summary is there (${done9:-0} ok, ${pending9:-0} pending)"
fz resume9 run -q -j 2 --resume -o "$tmp/k9" "$tmp/big.yaml"
[ $rc -eq 0 ] && cmp -s "$tmp/full/notch/summary.csv" "$tmp/k9/notch/summary.csv"
ok $? "--resume after SIGKILL completes the same summary, byte for byte"
cp "$tmp/cut/flexzoo-run.json" "$tmp/manifest.before"
fz tamper run -q --resume -o "$tmp/cut" "$tmp/big.yaml"
[ $rc -eq 1 ] && grep -q 'cannot resume .*summary.csv:7: variant 5 has hinge.params.tmin = 9.99 there' "$tmp/tamper.err" &&
  cmp -s "$tmp/manifest.before" "$tmp/cut/flexzoo-run.json" &&
  grep -q '^5,ok,9.99' "$tmp/cut/notch/summary.csv"
ok $? "--resume refuses a row whose values are not the scenario's, before anything is written"
diag "$tmp/tamper.err"
echo "# another scenario" >>"$tmp/big.yaml"
fz other run -q --resume -o "$tmp/cut" "$tmp/big.yaml"
[ $rc -eq 1 ] && grep -q 'cannot resume: the last run into' "$tmp/other.err"
ok $? "--resume refuses the summary of another (or a changed) scenario"

# output.variants: each variant's rows too.
study "$tmp/v.yaml" 3 2 ", variants: true"
fz var run -o "$tmp/var" "$tmp/v.yaml"
nfiles=$(ls "$tmp/var/notch" | grep -c '^0000[0-5]\.csv$')
last=$(tail -n 1 "$tmp/var/notch/00004.csv" | cut -d, -f2)
end=$(sed -n 6p "$tmp/var/notch/summary.csv" | cut -d, -f6)
[ $rc -eq 0 ] && [ "$nfiles" -eq 6 ] && [ "$last" = "$end" ] &&
  head -n 1 "$tmp/var/notch/00004.csv" | grep -q '^theta_deg,torque_Nmm,stiffness'
ok $? "output.variants: NAME/00000.csv ... 00005.csv, the last row's torque the summary's torque@end ($last, $end)"

# The study's figure.
grep -q '^\$g1 << EOD' "$tmp/j1/plots/notch-sweep.gp" &&
  grep -q 'one curve per value of material.E' "$tmp/j1/plots/notch-sweep.gp"
ok $? "plots/notch-sweep.gp: each metric against tmin, a curve per E"
if grep '^#define FZ_GNUPLOT ""' "$FZ_TOP_BUILDDIR/config.h" >/dev/null 2>&1; then
  skip "flexzoo configured without gnuplot" "the study's figure is drawn"
else
  [ -s "$tmp/j1/plots/notch-sweep.svg" ] && [ -s "$tmp/j1/plots/notch-sweep.png" ]
  ok $? "the study's figure is drawn (SVG and PNG)"
fi

# Single cases in threads: committed in scenario order, the same files and
# messages as one thread's.
cat >"$tmp/plain.yaml" <<'EOS'
flexzoo: 1
defaults:
  output: {every: 5, quantities: [torque, stiffness, icr_distance], plots: false}
cases:
  - {name: leaf, hinge: {plugin: leaf}}
  - {name: circular, hinge: {plugin: circular}, discretization: {control_points: 6}}
  - {name: two, hinge: {plugin: two-flexure-cross}}
  - {name: solid, hinge: {plugin: solid-cross}, discretization: {control_points: 9}}
  - {name: ellipse, hinge: {plugin: elliptical}, drive: {to: 30}}
EOS
fz p1 run -j 1 -o "$tmp/p1" "$tmp/plain.yaml"
r1=$rc
fz p2 run -j 2 -o "$tmp/p2" "$tmp/plain.yaml"
same=0
for f in leaf circular two solid ellipse; do
  cmp -s "$tmp/p1/$f.csv" "$tmp/p2/$f.csv" || same=1
done
[ $r1 -eq 0 ] && [ $rc -eq 0 ] && [ $same -eq 0 ] && cmp -s "$tmp/p1.err" "$tmp/p2.err"
ok $? "five single cases with -j 2: the same CSVs and messages as with -j 1"

# Usage errors.
fz j0 run -j 0 -o "$tmp/u" "$tmp/s.yaml"
[ $rc -eq 2 ] && grep -q '\-j takes a number of threads' "$tmp/j0.err"
ok $? "-j 0 is a usage error"
fz sh22 run --shard 2/2 -o "$tmp/u" "$tmp/s.yaml"
[ $rc -eq 2 ] && grep -q 'shard takes K/N with 0 <= K < N' "$tmp/sh22.err"
ok $? "--shard 2/2 is a usage error"

# Memory: 10 times the variants, the same peak (within 10 MB).
cat >"$tmp/m.yaml" <<'EOS'
flexzoo: 1
cases:
  - name: mem
    hinge: {plugin: leaf}
    discretization: {control_points: 5}
    drive: {to: 10}
    solver: {max_step: 5}
    output: {every: 5, quantities: [torque], plots: false}
    sweep:
      vary:
        material.E: {from: 1000, to: 100000, steps: NV}
EOS
if [ -n "${FZ_SANITIZERS:-}" ]; then
  skip "built with sanitizers (ASan's quarantine holds freed memory)" \
    "10^4 variants peak at the memory of 10^3 (within 10 MB)"
else
sed 's/NV/1000/' "$tmp/m.yaml" >"$tmp/m3.yaml"
sed 's/NV/10000/' "$tmp/m.yaml" >"$tmp/m4.yaml"
"$maxrss" "$flexzoo" run -q -j 2 -o "$tmp/m3" "$tmp/m3.yaml" 2>"$tmp/m3.err"
r3=$(sed -n 's/^maxrss: //p' "$tmp/m3.err")
"$maxrss" "$flexzoo" run -q -j 2 -o "$tmp/m4" "$tmp/m4.yaml" 2>"$tmp/m4.err"
rc=$?
r4=$(sed -n 's/^maxrss: //p' "$tmp/m4.err")
[ $rc -eq 0 ] && [ -n "$r3" ] && [ -n "$r4" ] &&
  [ "$(wc -l <"$tmp/m4/mem/summary.csv")" -eq 10001 ] &&
  [ $((r4 - r3)) -lt 10240 ]
ok $? "10^4 variants peak at ${r4:-?} KiB, 10^3 at ${r3:-?} KiB (within 10 MB)"
fi

# MPI (built --with-mpi): three ranks, the same bytes.
if ! "$flexzoo" --version | grep -q MPI; then
  skip "flexzoo built without MPI (./configure --with-mpi)" "3 MPI ranks write the same summary"
elif ! command -v mpirun >/dev/null 2>&1; then
  skip "no mpirun" "3 MPI ranks write the same summary"
else
  flags=
  if mpirun --version 2>&1 | grep -qi 'open mpi'; then
    flags="--oversubscribe"
    [ "$(id -u)" -eq 0 ] && flags="$flags --allow-run-as-root"
  fi
  # shellcheck disable=SC2086
  mpirun $flags -n 3 "$flexzoo" run -j 1 -o "$tmp/mpi" "$tmp/s.yaml" \
    >"$tmp/mpi.out" 2>"$tmp/mpi.err" </dev/null
  rc=$?
  [ $rc -eq 0 ] && cmp -s "$tmp/j1/notch/summary.csv" "$tmp/mpi/notch/summary.csv"
  ok $? "mpirun -n 3: the same summary, byte for byte"
  diag "$tmp/mpi.err"
  # shellcheck disable=SC2086
  mpirun $flags -n 2 "$flexzoo" run -j 2 -o "$tmp/mpi2" "$tmp/bad.yaml" \
    >/dev/null 2>"$tmp/mpi2.err" </dev/null
  rc=$?
  [ $rc -eq 1 ] && cmp -s "$tmp/bad/bad/summary.csv" "$tmp/mpi2/bad/summary.csv"
  ok $? "mpirun -n 2 x 2 threads: the failing variant's study, the same bytes"
fi

echo "1..$n"
exit $failed
