#!/bin/sh
# Output nobody can corrupt (issue 12): every finding of the issue, run
# against the real flexzoo program. Links in the output's place (as another
# user, in a sticky shared directory, and in a read-only one: run as
# non-root users made up for the test with setpriv, skipped with a reason
# where that is impossible), a plots directory that is a link, interrupts
# while writing and while plotting, a reused output directory (a failed
# case, another format, another scenario, two runs at once, --clean),
# limits that check enforces, extreme inputs for -o, standard output that
# cannot be written, bytes that are not UTF-8 in a path, exact range
# messages, and plugins refused, shadowed or writable by anyone. Prints TAP.

: "${FZ_TOP_SRCDIR:?FZ_TOP_SRCDIR not set (run through make check)}"
: "${FZ_TOP_BUILDDIR:?FZ_TOP_BUILDDIR not set (run through make check)}"
: "${FLEXZOO_PLUGIN_PATH:?FLEXZOO_PLUGIN_PATH not set (run through make check)}"
flexzoo=$FZ_TOP_BUILDDIR/flexzoo
plugins=$FZ_TOP_BUILDDIR/plugins
broken=$FZ_TOP_BUILDDIR/tests/plugin/broken
tmp=$FZ_TOP_BUILDDIR/tests/cli/t-integrity.tmp.$$
[ -x "$flexzoo" ] || { echo "Bail out! $flexzoo not built"; exit 1; }

. "$FZ_TOP_SRCDIR/tests/tap.sh"
tap_tmpdir "$tmp"
chmod 755 "$tmp"

fz() { # fz OUT ARGS...: stdout OUT.out, stderr OUT.err, status $rc
  out=$1
  shift
  "$flexzoo" "$@" >"$tmp/$out.out" 2>"$tmp/$out.err" </dev/null
  rc=$?
}
scene() { cat >"$tmp/$1.yaml"; chmod 644 "$tmp/$1.yaml"; }
has() { grep -F -- "$2" "$tmp/$1.err" >/dev/null; } # has OUT TEXT
no_temps() { ! find "$1" -name '.*.tmp-*' -o -name '.scratch-*' | grep . >/dev/null; }

scene leaf <<'EOF'
flexzoo: 1
defaults:
  output: {every: 1, quantities: [torque, reference_point], plots: false}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF

echo "1..36"

# ------------------------------------------------ links, as other users ---
# Users made up for the test (no passwd entry is needed): the victim runs
# flexzoo, the attacker plants links. Both in one group, for the shared
# directory: sticky and group-writable (Linux's protected_symlinks only
# guards world-writable ones, so the link would be followed there).
victim=47001 attacker=47002 group=47000
asuser() { u=$1; shift; setpriv --reuid="$u" --regid="$group" --clear-groups "$@"; }
users=
if [ "$(id -u)" -ne 0 ]; then
  users="not root: cannot run as two made-up users"
elif ! command -v setpriv >/dev/null 2>&1; then
  users="no setpriv (util-linux) to run as another user"
elif ! asuser "$victim" test -x "$flexzoo"; then
  users="the build tree is not reachable by other users"
fi
if [ -z "$users" ]; then
  mkdir "$tmp/victim" "$tmp/shared" "$tmp/ro"
  echo "the victim's thesis" >"$tmp/victim/thesis.tex"
  chown "$victim:$group" "$tmp/victim" "$tmp/victim/thesis.tex"
  chmod 700 "$tmp/victim"
  chown "0:$group" "$tmp/shared"
  chmod 1770 "$tmp/shared"
  asuser "$attacker" ln -s "$tmp/victim/thesis.tex" "$tmp/shared/leaf.csv"
  asuser "$victim" env FLEXZOO_PLUGIN_PATH="$plugins" "$flexzoo" run \
    "$tmp/leaf.yaml" -o "$tmp/shared" >"$tmp/sticky.out" 2>"$tmp/sticky.err"
  rc=$?
  [ "$(cat "$tmp/victim/thesis.tex")" = "the victim's thesis" ]
  ok $? "sticky shared directory, another user's link at leaf.csv: the victim's file is untouched"
  [ $rc -eq 1 ] && has sticky "cannot replace $tmp/shared/leaf.csv" && has sticky "sticky"
  ok $? "... and the run fails saying the file belongs to another user (exit $rc)"
  diag "$tmp/sticky.err"
  # A read-only output directory with a link in it (made by the owner
  # before the directory was locked down).
  chown "$victim:$group" "$tmp/ro"
  asuser "$victim" ln -s "$tmp/victim/thesis.tex" "$tmp/ro/leaf.csv"
  chmod 555 "$tmp/ro"
  asuser "$victim" env FLEXZOO_PLUGIN_PATH="$plugins" "$flexzoo" run \
    "$tmp/leaf.yaml" -o "$tmp/ro" >"$tmp/ro.out" 2>"$tmp/ro.err"
  rc=$?
  [ $rc -eq 1 ] && [ "$(cat "$tmp/victim/thesis.tex")" = "the victim's thesis" ]
  ok $? "read-only output directory with a link: exit 1, the target untouched (exit $rc)"
  diag "$tmp/ro.err"
  chmod 755 "$tmp/ro"
else
  for t in 1 2 3; do skip "$users" "links planted by another user"; done
fi

# ------------------------------------------------ links, one's own -------
mkdir -p "$tmp/elsewhere" "$tmp/o3"
echo sentinel >"$tmp/elsewhere/fig7-torque-normalised.gp"
echo sentinel >"$tmp/elsewhere/fig7-torque-normalised.svg"
ln -s ../elsewhere "$tmp/o3/plots"
scene plots <<'EOF'
flexzoo: 1
defaults:
  output: {every: 10, quantities: [torque], plots: true}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz plotlink run "$tmp/plots.yaml" -o "$tmp/o3"
[ $rc -eq 1 ] && has plotlink "symbolic link" &&
  [ "$(cat "$tmp/elsewhere/fig7-torque-normalised.gp")" = sentinel ] &&
  [ "$(cat "$tmp/elsewhere/fig7-torque-normalised.svg")" = sentinel ]
ok $? "out/plots a link to another directory: refused, that directory untouched (exit $rc)"
diag "$tmp/plotlink.err"

mkdir "$tmp/realdir"
ln -s realdir "$tmp/linkdir"
fz outlink run "$tmp/leaf.yaml" -o "$tmp/linkdir"
[ $rc -eq 1 ] && has outlink "symbolic link" && [ ! -e "$tmp/realdir/leaf.csv" ]
ok $? "-o naming a link: refused before anything is written (exit $rc)"

fz twice run "$tmp/leaf.yaml" -o "$tmp/o4"
ln -s "$tmp/victim-own" "$tmp/o4/leaf.json.tmp" 2>/dev/null
echo mine >"$tmp/mine"
rm -f "$tmp/o4/leaf.csv" && ln -s "$tmp/mine" "$tmp/o4/leaf.csv"
fz twice2 run "$tmp/leaf.yaml" -o "$tmp/o4"
[ $rc -eq 0 ] && [ ! -L "$tmp/o4/leaf.csv" ] && [ "$(cat "$tmp/mine")" = mine ]
ok $? "a link of one's own at leaf.csv is replaced by the file, its target untouched"

# ------------------------------------------------ the manifest -----------
m=$tmp/o4/flexzoo-run.json
grep -q '"complete": true' "$m" && tail -n 2 "$m" | grep -q '"complete": true' &&
  grep -q "\"name\": \"leaf.csv\", \"rows\": 91" "$m" &&
  grep -q "\"sha256\": \"$(sha256sum <"$tmp/leaf.yaml" | cut -d' ' -f1)\"" "$m"
ok $? "manifest: complete last, leaf.csv with 91 rows, the scenario's SHA-256"
sum=$(sha256sum <"$tmp/o4/leaf.csv" | cut -d' ' -f1)
grep -q "\"name\": \"leaf.csv\", .*\"sha256\": \"$sum\"" "$m"
ok $? "manifest: the SHA-256 of leaf.csv is that of the file on disk"

# ------------------------------------------------ interrupts -------------
# Long enough to be interrupted: converged notch hinges at 0.05 deg.
{
  echo "flexzoo: 1"
  echo "defaults:"
  echo "  discretization: {control_points: 56, degree: 5, quadrature: 6, knots: graded}"
  echo "  output: {every: 0.05, quantities: [torque, stiffness, inflection], plots: false}"
  echo "cases:"
  for i in 1 2 3 4 5 6 7 8; do
    echo "  - name: c$i"
    echo "    hinge: {plugin: circular}"
  done
} >"$tmp/slow.yaml"
for sig in TERM INT; do
  "$flexzoo" run "$tmp/slow.yaml" -o "$tmp/sig$sig" >"$tmp/sig$sig.out" \
    2>"$tmp/sig$sig.err" &
  pid=$!
  # Wait until a case has been written, then interrupt.
  w=0
  while [ $w -lt 200 ] && [ ! -s "$tmp/sig$sig/c1.csv" ]; do
    sleep 0.05; w=$((w + 1))
  done
  kill -$sig $pid
  wait $pid
  rc=$?
  want=143; [ $sig = INT ] && want=130
  bad=
  no_temps "$tmp/sig$sig" || bad="$bad temporaries left;"
  grep -q '"complete": false' "$tmp/sig$sig/flexzoo-run.json" || bad="$bad manifest says complete;"
  for f in "$tmp/sig$sig"/c*.csv; do
    [ -e "$f" ] || continue
    s=$(sha256sum <"$f" | cut -d' ' -f1)
    grep -q "\"sha256\": \"$s\"" "$tmp/sig$sig/flexzoo-run.json" || bad="$bad $(basename "$f") not as listed;"
    [ "$(wc -l <"$f")" -eq 1802 ] || bad="$bad $(basename "$f") cut;"
  done
  [ $rc -eq $want ] && [ -z "$bad" ]
  ok $? "SIG$sig while writing: exit $want, no temporary left, every CSV whole and as the manifest lists it, not complete (exit $rc;$bad)"
done

# A gnuplot that takes its time (FLEXZOO_GNUPLOT): flexzoo is stopped while
# it draws, and it must not live on writing into the output directory.
cat >"$tmp/slow-gnuplot" <<EOF
#!/bin/sh
echo \$\$ >"$tmp/gnuplot.pid"
sleep 5
echo late >"$tmp/gp/plots/late-picture"
EOF
chmod 755 "$tmp/slow-gnuplot"
FLEXZOO_GNUPLOT=$tmp/slow-gnuplot "$flexzoo" run "$tmp/plots.yaml" -o "$tmp/gp" \
  >"$tmp/gp.out" 2>"$tmp/gp.err" &
pid=$!
w=0
while [ $w -lt 200 ] && [ ! -s "$tmp/gnuplot.pid" ]; do
  sleep 0.05; w=$((w + 1))
done
kill -TERM $pid
wait $pid
rc=$?
sleep 0.5
child=$(cat "$tmp/gnuplot.pid" 2>/dev/null)
alive=no
case $(ps -o stat= -p "${child:-0}" 2>/dev/null) in
Z*|'') ;;
*) alive=yes ;;
esac
left=$(find "$tmp/gp" -name '.*.tmp-*' -o -name '.scratch-*' | tr '\n' ' ')
[ -n "$child" ] && [ $alive = no ] && [ -z "$left" ] && [ $rc -eq 143 ]
ok $? "SIGTERM while gnuplot draws: gnuplot stopped too, no scratch left, exit 143 (exit $rc, gnuplot alive: $alive, left: $left)"
[ -n "$child" ] && kill "$child" 2>/dev/null

# ------------------------------------------------ a reused directory -----
fz reuse1 run "$tmp/leaf.yaml" -o "$tmp/re"
scene leafjson <<'EOF'
flexzoo: 1
defaults:
  output: {every: 1, quantities: [torque], formats: [json], plots: false}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz reuse2 run "$tmp/leafjson.yaml" -o "$tmp/re"
[ $rc -eq 0 ] && has reuse2 "leaf.csv" && has reuse2 "stale" &&
  grep -A2 '"stale": \[' "$tmp/re/flexzoo-run.json" | grep -q '"leaf.csv"'
ok $? "a rerun with formats: [json]: the old leaf.csv is listed as stale, with a warning"
fz reuse3 run --clean "$tmp/leafjson.yaml" -o "$tmp/re"
[ $rc -eq 0 ] && [ ! -e "$tmp/re/leaf.csv" ] && [ -s "$tmp/re/leaf.json" ] &&
  grep -q '"stale": \[\]' "$tmp/re/flexzoo-run.json"
ok $? "--clean removes it; nothing stale left"

scene other <<'EOF'
flexzoo: 1
defaults:
  output: {every: 10, quantities: [torque], plots: false}
cases:
  - name: circ
    hinge: {plugin: circular}
EOF
fz reuse4 run "$tmp/other.yaml" -o "$tmp/re"
[ $rc -eq 0 ] && grep -A3 '"stale": \[' "$tmp/re/flexzoo-run.json" | grep -q '"leaf.json"'
ok $? "another scenario into the same directory: the first one's files are stale"

scene failing <<'EOF'
flexzoo: 1
defaults:
  output: {every: 1, quantities: [torque, reference_point], plots: false}
cases:
  - name: leaf
    hinge: {plugin: leaf}
    solver: {max_iterations: 1, tolerance: 1e-15}
EOF
fz ok1 run "$tmp/leaf.yaml" -o "$tmp/fail"
fz fail1 run "$tmp/failing.yaml" -o "$tmp/fail"
[ $rc -eq 1 ] && [ ! -e "$tmp/fail/leaf.csv" ] && [ ! -e "$tmp/fail/leaf.json" ] &&
  grep -q '"failed_cases": \["leaf"\]' "$tmp/fail/flexzoo-run.json"
ok $? "a case that fails leaves no earlier file of its name; the manifest names it (exit $rc)"
diag "$tmp/fail1.err"

"$flexzoo" run "$tmp/slow.yaml" -o "$tmp/busy" >/dev/null 2>&1 &
pid=$!
w=0
while [ $w -lt 200 ] && [ "$(cat "$tmp/busy/.flexzoo.lock" 2>/dev/null)" != "$pid" ]; do
  sleep 0.05; w=$((w + 1))
done
fz busy run "$tmp/leaf.yaml" -o "$tmp/busy"
kill -TERM $pid 2>/dev/null
wait $pid 2>/dev/null
[ $rc -eq 1 ] && has busy "in use by another flexzoo run (process $pid)"
ok $? "two runs into one directory: the second refuses, naming the first's process (exit $rc)"
diag "$tmp/busy.err"

# ------------------------------------------------ limits ---------------
scene every <<'EOF'
flexzoo: 1
defaults:
  output: {every: 1e-9}
cases:
  - name: leaf
    hinge: {plugin: leaf}
EOF
fz every check "$tmp/every.yaml"
[ $rc -eq 1 ] && has every "every.yaml:3:12:" && has every "asks for 9e+10 rows" &&
  has every "the limit is 1000000"
ok $? "output.every: 1e-9: check refuses at its key, with the rows asked and the limit (exit $rc)"
scene step <<'EOF'
flexzoo: 1
cases:
  - name: leaf
    hinge: {plugin: leaf}
    solver: {max_step: 1e-12}
EOF
fz step check "$tmp/step.yaml"
[ $rc -eq 1 ] && has step "step.yaml:5:14:" && has step "needs at least 9e+13 steps"
ok $? "solver.max_step: 1e-12: check refuses, with the steps it would take (exit $rc)"
scene tstep <<'EOF'
flexzoo: 1
cases:
  - name: dyn
    hinge: {plugin: leaf}
    solver: {kind: dynamic, time_step: 1e-7}
    output: {quantities: [torque]}
EOF
fz tstep check "$tmp/tstep.yaml"
[ $rc -eq 1 ] && has tstep "1e+08 time steps" && has tstep "time_step >= 1e-05 s"
ok $? "a dynamic time_step of 1e-7 s over 10 s: check refuses and says what would do (exit $rc)"
{
  echo "flexzoo: 1"
  echo "defaults:"
  echo "  discretization: {control_points: 10000, degree: 5, quadrature: 6, knots: graded}"
  echo "cases:"
  i=0
  while [ $i -lt 4096 ]; do
    echo "  - {name: c$i, hinge: {plugin: circular}}"
    i=$((i + 1))
  done
} >"$tmp/heavy.yaml"
fz heavy check "$tmp/heavy.yaml"
[ $rc -eq 0 ] && grep -q "4096 checked with 256 control points per beam" "$tmp/heavy.out"
ok $? "check of 4096 cases of 10000 control points: checked at reduced size, and says so (exit $rc)"

# ------------------------------------------------ -o and standard output ---
: >"$tmp/plainfile"
scene late <<'EOF'
flexzoo: 1
cases:
  - name: leaf
    hinge: {plugin: leaf}
    solver: {max_iterations: 1, tolerance: 1e-15}
EOF
fz ofile run "$tmp/late.yaml" -o "$tmp/plainfile"
[ $rc -eq 1 ] && has ofile "not a directory" && ! has ofile "solver failed"
ok $? "-o naming a regular file: refused before any case is solved (exit $rc)"
ln -s "$tmp/nowhere" "$tmp/dangling"
fz odangle run "$tmp/late.yaml" -o "$tmp/dangling"
[ $rc -eq 1 ] && has odangle "$tmp/dangling" && has odangle "symbolic link" &&
  ! has odangle "solver failed" && [ ! -e "$tmp/nowhere" ]
ok $? "-o naming a dangling link: refused before any case is solved, nothing made at its target (exit $rc)"
fz oempty run "$tmp/leaf.yaml" -o ''
[ $rc -eq 2 ] && has oempty "must not be empty"
ok $? "-o '': a usage error, exit 2 (exit $rc)"
long=$tmp/$(printf 'd%.0s' $(seq 1 200))
while [ ${#long} -lt 4088 ]; do long=$long/dddddddddddddddddddddddddddddddddddddddddddddddd; done
long=$(printf '%s' "$long" | cut -c1-4088)
fz olong run "$tmp/leaf.yaml" -o "$long"
[ $rc -eq 1 ] && has olong "longer than" && ! find "$tmp" -name 'leaf.c' | grep -q .
ok $? "a 4088-byte -o: refused, no file named with a cut name (exit $rc)"
for cmd in list "describe leaf" "check $tmp/leaf.yaml"; do
  "$flexzoo" $cmd >/dev/full 2>"$tmp/full.err"
  rc=$?
  [ $rc -ne 0 ] && grep -q "writing standard output" "$tmp/full.err"
  ok $? "flexzoo $cmd > /dev/full: non-zero exit and a message (exit $rc)"
done

# ------------------------------------------------ bytes and numbers ------
mkdir "$tmp/ww-rel"
ln -s "$plugins/leaf.la" "$tmp/ww-rel/leaf.la"
ln -s "$plugins/.libs" "$tmp/ww-rel/.libs"
weird=$tmp/pl$(printf '\377')ugins
mkdir "$weird"
ln -s "$plugins/leaf.la" "$weird/leaf.la"
ln -s "$plugins/.libs" "$weird/.libs"
FLEXZOO_PLUGIN_PATH=$weird fz weird run "$tmp/leaf.yaml" -o "$tmp/weird"
[ $rc -eq 0 ] && iconv -f UTF-8 -t UTF-8 "$tmp/weird/leaf.json" >/dev/null 2>&1 &&
  grep -q "$(printf 'pl\357\277\275ugins')" "$tmp/weird/leaf.json"
ok $? "a plugin directory whose name is not UTF-8: CASE.json stays valid UTF-8 (U+FFFD)"
(cd "$tmp" && FLEXZOO_PLUGIN_PATH=ww-rel "$flexzoo" run "$tmp/leaf.yaml" \
  -o "$tmp/rel" >/dev/null 2>&1)
grep -q "\"file\": \"$tmp/ww-rel/leaf.la\"" "$tmp/rel/leaf.json"
ok $? "a relative FLEXZOO_PLUGIN_PATH: CASE.json records the plugin by its absolute path"
scene ratio <<'EOF'
flexzoo: 1
cases:
  - name: e
    hinge: {plugin: elliptical, params: {ratio: 1000.0000000001}}
EOF
fz ratio check "$tmp/ratio.yaml"
[ $rc -eq 1 ] && has ratio "ratio = 1000.0000000001" && has ratio "[0.001, 1000]"
ok $? "a value just outside its range is printed exactly (exit $rc)"

# ------------------------------------------------ plugins ---------------
scene wabi <<'EOF'
flexzoo: 1
cases:
  - name: w
    hinge: {plugin: wrong-abi}
EOF
FLEXZOO_PLUGIN_PATH=$broken:$plugins fz wabi check "$tmp/wabi.yaml"
[ $rc -eq 1 ] && has wabi "wrong_abi.la was refused: ABI major 2"
ok $? "check names why a requested plugin was refused (exit $rc)"
FLEXZOO_PLUGIN_PATH=$broken:$plugins fz wabid describe wrong-abi
[ $rc -eq 1 ] && has wabid "was refused: ABI major 2"
ok $? "describe too (exit $rc)"
FLEXZOO_PLUGIN_PATH=$broken:$plugins fz shadow check "$tmp/leaf.yaml"
has shadow "warning" && has shadow "$plugins/leaf.la" && has shadow "$broken/dup_leaf.la"
ok $? "a plugin shadowing a shipped one by name: a warning naming both files"
mkdir "$tmp/ww"
ln -s "$plugins/leaf.la" "$tmp/ww/leaf.la"
ln -s "$plugins/.libs" "$tmp/ww/.libs"
chmod 777 "$tmp/ww"
FLEXZOO_PLUGIN_PATH=$tmp/ww fz ww check "$tmp/leaf.yaml"
[ $rc -eq 1 ] && has ww "may be written by anyone"
ok $? "a plugin directory anyone may write: refused with the reason (exit $rc)"
FLEXZOO_PLUGIN_PATH=$tmp/ww fz ww2 check --allow-insecure-plugins "$tmp/leaf.yaml"
[ $rc -eq 0 ]
ok $? "... loaded with --allow-insecure-plugins (exit $rc)"
cp "$plugins/.libs/leaf.so" "$tmp/wwfile.so" && chmod 666 "$tmp/wwfile.so"
mkdir "$tmp/wwf" && mv "$tmp/wwfile.so" "$tmp/wwf/leaf.so"
FLEXZOO_PLUGIN_PATH=$tmp/wwf fz wwf check "$tmp/leaf.yaml"
[ $rc -eq 1 ] && has wwf "the file may be written by anyone"
ok $? "a plugin file anyone may write: refused (exit $rc)"

exit 0
