#!/bin/sh
# check_layers.sh OBJDIR — the layering of src/ (README, "Code map"), checked three ways:
#   1. includes: a file of src/LAYER/ includes only headers of its own or a lower layer, by their
#      folder ("model/vehicle.h"); cli/ includes only the public ttbi.h, cli/ headers and base/
#      headers (base/ is the platform support library); the include graph has no cycle;
#   2. calls: every symbol an object of OBJDIR/LAYER/ uses from another object of the library is
#      defined in its own or a lower layer (nm), so no lower layer calls up; an object of cli/
#      uses of the library only the public ttbi_* functions and base/;
#   3. the call graph of the objects (A.o -> B.o when A uses a symbol that B defines, within and
#      across layers) has no cycle (tsort), so every object can be read and tested after the
#      objects it calls.
# Exit 1 with one line per violation (a cycle: the objects on it).
set -u
objdir=${1:-build/obj}
layers="base case model assemble output solve fit cli"
rank() { i=0; for l in $layers; do [ "$l" = "$1" ] && { echo $i; return; }; i=$((i + 1)); done; echo 99; }
fail=0
edges=$(mktemp) defs=$(mktemp) uses=$(mktemp) calls=$(mktemp)
trap 'rm -f "$edges" "$defs" "$uses" "$calls"' EXIT

for layer in $layers; do
  r=$(rank "$layer")
  for f in src/"$layer"/*.c src/"$layer"/*.h; do
    [ -f "$f" ] || continue
    for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
      [ "$inc" = ttbi.h ] && continue
      to=${inc%%/*}
      if [ "$to" = "$inc" ] || [ ! -f "src/$inc" ]; then
        echo "$f: includes \"$inc\", which is not a header of src/LAYER/"; fail=1; continue
      fi
      echo "$f src/$inc" >>"$edges"
      if [ "$layer" = cli ] && [ "$to" != cli ] && [ "$to" != base ]; then
        echo "$f: the command line includes the library's internal \"$inc\" (only ttbi.h, cli/ and base/)"
        fail=1
      elif [ "$(rank "$to")" -gt "$r" ]; then
        echo "$f: layer $layer includes \"$inc\" of the higher layer $to"; fail=1
      fi
    done
  done
done
if ! tsort "$edges" >/dev/null 2>&1; then
  echo "include cycle:"; tsort "$edges" 2>&1 >/dev/null | sed 's/^/  /'; fail=1
fi

# Every symbol defined (SYMBOL OBJECT LAYER) and used (OBJECT LAYER SYMBOL) by an object.
for layer in $layers; do
  for o in "$objdir/$layer"/*.o; do
    [ -f "$o" ] || continue
    nm --defined-only -g "$o" | awk -v o="$o" -v l="$layer" 'NF >= 3 {print $3, o, l}' >>"$defs"
    nm -u "$o" | awk -v o="$o" -v l="$layer" '{print o, l, $2}' >>"$uses"
  done
done
# Each use resolved to the object defining it: USER USER_LAYER SYMBOL DEFINER DEFINER_LAYER.
awk 'NR == FNR {if (!($1 in obj)) {obj[$1] = $2; lay[$1] = $3}; next}
     ($3 in obj) {print $1, $2, $3, obj[$3], lay[$3]}' "$defs" "$uses" >"$calls"
violations=$(awk -v layers="$layers" '
  BEGIN {n = split(layers, a, " "); for (i = 1; i <= n; i++) r[a[i]] = i}
  r[$5] > r[$2] {print $1 ": layer " $2 " calls " $3 " of the higher layer " $5; next}
  $2 == "cli" && $5 != "cli" && $5 != "base" && $3 !~ /^ttbi_/ {
    print $1 ": the command line calls " $3 " of " $4 ", not a public ttbi_* function" }' "$calls")
if [ -n "$violations" ]; then echo "$violations"; fail=1; fi

# The object call graph: tsort reports each cycle it breaks, one object a line.
awk '$1 != $4 {print $1, $4}' "$calls" | sort -u >"$edges"
if ! tsort "$edges" >/dev/null 2>&1; then
  echo "call cycles between objects (each: the objects on one cycle):"
  tsort "$edges" 2>&1 >/dev/null | awk -v d="$objdir/" '
    /input contains a loop/ {print "  cycle:"; next}
    {sub(/^tsort: /, ""); if (index($0, d) == 1) $0 = substr($0, length(d) + 1); print "    " $0}'
  fail=1
fi
[ $fail -eq 0 ] && echo "layers: includes and calls go one way (base < case < model < assemble < output < solve < fit < cli), no object calls in a cycle"
exit $fail
