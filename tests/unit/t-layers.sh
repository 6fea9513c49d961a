#!/bin/sh
# The layer rule of the engine (issue 11): the numerics (engine/numerics/ and
# the public headers they are declared in) know nothing of scenarios, YAML,
# output files or plots, and the helpers in engine/util/ know nothing of
# either. Checked on the #include lines of every file. Prints TAP.

: "${FZ_TOP_SRCDIR:?FZ_TOP_SRCDIR not set (run through make check)}"
. "$FZ_TOP_SRCDIR/tests/tap.sh"
cd "$FZ_TOP_SRCDIR/engine" || { echo "Bail out! no engine/"; exit 1; }

# Public headers that belong to the numerics layer.
numeric_public="plugin settings model solver invariants"

# check LAYER FILES...: every include of FILES is allowed for LAYER.
bad=""
check() {
  layer=$1
  shift
  for f in "$@"; do
    [ -f "$f" ] || continue
    dir=$(dirname "$f")
    # One include per line: the target with its delimiters.
    for inc in $(sed -n 's/^[ \t]*#[ \t]*include[ \t]*\([<"][^>"]*[>"]\).*/\1/p' "$f"); do
      name=$(printf '%s' "$inc" | sed 's/^[<"]//; s/[>"]$//')
      allowed=0
      case $inc in
      \<flexzoo/*)
        stem=$(basename "$name" .h)
        for p in $numeric_public; do
          [ "$stem" = "$p" ] && allowed=1
        done
        [ "$layer" = util ] && [ "$stem" != plugin ] && allowed=0
        ;;
      \<yaml.h\>) allowed=0 ;;
      \<*) allowed=1 ;;
      \"config.h\") allowed=1 ;;
      \"util/*) allowed=1 ;;
      \"*)
        # A sibling of the same layer.
        [ -f "$dir/$name" ] && allowed=1
        ;;
      esac
      [ $allowed -eq 1 ] || bad="$bad $f:$name"
    done
  done
}

echo "1..3"

check numerics numerics/*.c numerics/*.h
ok "$([ -z "$bad" ] && echo 0 || echo 1)" \
  "engine/numerics/ includes nothing of scenarios, output or plots"
[ -z "$bad" ] || say "not allowed:$bad"

bad=""
for p in $numeric_public; do
  check numerics "flexzoo/$p.h"
done
ok "$([ -z "$bad" ] && echo 0 || echo 1)" \
  "the numerics' public headers ($numeric_public) include only each other"
[ -z "$bad" ] || say "not allowed:$bad"

bad=""
check util util/*.c util/*.h
ok "$([ -z "$bad" ] && echo 0 || echo 1)" \
  "engine/util/ includes nothing but system headers and plugin.h"
[ -z "$bad" ] || say "not allowed:$bad"

exit 0
