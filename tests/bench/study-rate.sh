#!/bin/sh
# Parameter studies (issue 16): variants per hour of `flexzoo run` on this
# machine for
#   (a) the circular hinge at the paper's settings (6 control points, degree
#       3, uniform knots), torque and stiffness, 0-90 deg at 1 deg rows;
#   (b) the same converged (accuracy 1e-6, the default), torque, stiffness,
#       icr_distance and stress;
# with -j 1 and -j 2, with MPI ranks 1 and 2 (when FLEXZOO_MPI names a
# flexzoo built --with-mpi, or FLEXZOO is one), against one process per
# variant (the way a study was run before sweeps).
#
#   study-rate.sh [OUT_DIR]       (default tests/bench/results)
#
# `make bench-study` passes FLEXZOO and FLEXZOO_PLUGIN_PATH; writes
# OUT_DIR/study.md and prints it. Wall time from start to exit of the whole
# study (summary written); best of RUNS (default 3). About 2 minutes.
set -eu

out=${1:-tests/bench/results}
flexzoo=${FLEXZOO:-./flexzoo}
mpi=${FLEXZOO_MPI:-}
runs=${RUNS:-3}
work=$out/study
mkdir -p "$work"
if [ -z "$mpi" ] && "$flexzoo" --version | grep -q MPI; then mpi=$flexzoo; fi

# study FILE SETTINGS QUANTITIES N-TMIN N-E
study() {
  cat >"$1" <<EOS
flexzoo: 1
cases:
  - name: notch
    hinge: {plugin: circular}
    $2
    output: {every: 1, quantities: [$3], plots: false}
    sweep:
      vary:
        hinge.params.tmin: {from: 0.5, to: 3, steps: $4}
        material.E: {from: 1000, to: 100000, steps: $5, scale: log}
EOS
}
study "$work/a.yaml" "discretization: {control_points: 6}" \
  "torque, stiffness" 200 100
study "$work/b.yaml" "discretization: {accuracy: 1e-6}" \
  "torque, stiffness, icr_distance, stress" 40 20
na=20000
nb=800

now() { date +%s.%N; }
# best SECONDS-OF-RUNS CMD...: the shortest wall time of $runs runs
best() {
  b=
  i=0
  while [ $i -lt "$runs" ]; do
    t0=$(now)
    "$@" >/dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }
    t1=$(now)
    t=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
    if [ -z "$b" ] || awk -v t="$t" -v b="$b" 'BEGIN { exit !(t < b) }'; then
      b=$t
    fi
    i=$((i + 1))
  done
  echo "$b"
}
rate() { awk -v n="$1" -v t="$2" 'BEGIN { printf "%.3g", n * 3600 / t }'; }
ms() { awk -v t="$1" -v n="$2" 'BEGIN { printf "%.3g", t * 1000 / n }'; }

# One process per variant: the first 200 (a) / 40 (b) variants, each its
# own scenario.
single() { # single SETTINGS QUANTITIES N
  i=0
  while [ $i -lt "$3" ]; do
    tmin=$(awk -v i="$i" -v n="$3" 'BEGIN { print 0.5 + 2.5 * i / (n - 1) }')
    cat >"$work/one-$i.yaml" <<EOS
flexzoo: 1
cases:
  - name: one
    hinge: {plugin: circular, params: {tmin: $tmin}}
    $1
    output: {every: 1, quantities: [$2], plots: false}
EOS
    i=$((i + 1))
  done
}
per_process() { # per_process N
  i=0
  while [ $i -lt "$1" ]; do
    "$flexzoo" run -q -o "$work/one" "$work/one-$i.yaml" >/dev/null 2>&1
    i=$((i + 1))
  done
}

row() { # row LABEL N SECONDS
  printf '| %s | %s | %.3g | %s | %s |\n' "$1" "$2" "$3" "$(ms "$3" "$2")" \
    "$(rate "$2" "$3")"
}

{
  echo "# Parameter studies: variants per hour"
  echo
  echo "$(nproc) CPUs ($(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)); best of $runs runs, wall time of the whole study (summary written)."
  echo
  for w in a b; do
    if [ $w = a ]; then
      echo "## (a) circular, paper settings (6 cp, degree 3, uniform), torque + stiffness, 1 deg rows"
      n=$na
    else
      echo "## (b) circular, accuracy 1e-6, torque + stiffness + icr_distance + stress, 1 deg rows"
      n=$nb
    fi
    echo
    echo "| run | variants | s | ms / variant | variants / h |"
    echo "|---|---:|---:|---:|---:|"
    for j in 1 2; do
      t=$(best "$flexzoo" run -q -j $j -o "$work/out-$w" "$work/$w.yaml")
      row "-j $j" $n "$t"
    done
    if [ -n "$mpi" ] && command -v mpirun >/dev/null 2>&1; then
      flags=
      if mpirun --version 2>&1 | grep -qi 'open mpi'; then
        flags="--oversubscribe"
        [ "$(id -u)" -eq 0 ] && flags="$flags --allow-run-as-root"
      fi
      for r in 1 2; do
        # shellcheck disable=SC2086
        t=$(best mpirun $flags -n $r "$mpi" run -q -j 1 -o "$work/mpi-$w" "$work/$w.yaml")
        row "mpirun -n $r, -j 1" $n "$t"
      done
    else
      echo "| mpirun | (no flexzoo built --with-mpi) | | | |"
    fi
    if [ $w = a ]; then
      single "discretization: {control_points: 6}" "torque, stiffness" 200
      t=$(best per_process 200)
      row "one process per variant" 200 "$t"
    else
      single "discretization: {accuracy: 1e-6}" \
        "torque, stiffness, icr_distance, stress" 40
      t=$(best per_process 40)
      row "one process per variant" 40 "$t"
    fi
    echo
  done
} >"$work.md.tmp"
mv "$work.md.tmp" "$out/study.md"
cat "$out/study.md"
