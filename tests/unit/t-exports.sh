#!/bin/sh
# libflexzoo exports what its public headers declare and nothing else
# (issue 11: 31 of 90 exported symbols were in no public header). Reads the
# dynamic symbol table of the built library with nm. Prints TAP.

: "${FZ_TOP_SRCDIR:?FZ_TOP_SRCDIR not set (run through make check)}"
: "${FZ_TOP_BUILDDIR:?FZ_TOP_BUILDDIR not set (run through make check)}"
. "$FZ_TOP_SRCDIR/tests/tap.sh"
tmp=$FZ_TOP_BUILDDIR/tests/unit/t-exports.tmp.$$
tap_tmpdir "$tmp"

lib=$(ls "$FZ_TOP_BUILDDIR"/.libs/libflexzoo.so.[0-9]* 2>/dev/null | head -n 1)
echo "1..4"
if [ -z "$lib" ] || ! command -v nm >/dev/null 2>&1; then
  for i in 1 2 3 4; do skip "no shared libflexzoo or no nm" "exports"; done
  exit 0
fi

# Functions declared in the public headers (static inline ones are
# definitions, not declarations: the line starts with the name).
for h in "$FZ_TOP_SRCDIR"/engine/flexzoo/*.h; do
  sed -n 's/^[A-Za-z][A-Za-z0-9_ ]*[ *]\(fz_[A-Za-z0-9_]*\)(.*/\1/p' "$h"
done | sort -u >"$tmp/declared"
nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRW]$/ {print $3}' | sort -u \
  >"$tmp/exported"

comm -13 "$tmp/declared" "$tmp/exported" >"$tmp/extra"
ok "$([ -s "$tmp/extra" ] && echo 1 || echo 0)" \
  "every exported symbol is declared in a public header ($(wc -l <"$tmp/exported") exported)"
diag "$tmp/extra"
comm -23 "$tmp/declared" "$tmp/exported" >"$tmp/missing"
ok "$([ -s "$tmp/missing" ] && echo 1 || echo 0)" \
  "every function of the public headers is exported ($(wc -l <"$tmp/declared") declared)"
diag "$tmp/missing"
grep -qx fz_model_new "$tmp/exported" && grep -qx fz_static_run "$tmp/exported"
ok $? "fz_model_new and fz_static_run are exported"
! grep -qx fz_kkt_factor "$tmp/exported" && ! grep -qx fz_beam_init "$tmp/exported"
ok $? "internals (fz_kkt_factor, fz_beam_init) are not"
exit 0
