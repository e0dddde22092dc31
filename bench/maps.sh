#!/usr/bin/env bash
# maps.sh BUILD [REV...]: the 100 x 100 (V, k) limit-cycle maps, this build
# against previous commits built in the same run (default: ac03a27, the tree
# before the studies moved into the library, and main), alternating:
#   readme   the README's map: --start small --warm --polish --settle-tol 1e-3
#   default  the default options (both starts, settled to 1e-7)
# For each run the wall time and the CPU time (user + system) of the whole
# process; RUNS runs each (default 3), best and median. On a machine shared
# with other work the CPU time is the steadier measure.
set -euo pipefail
BUILD=$(cd "${1:?usage: bench/maps.sh BUILD [REV...]}" && pwd)
shift
revs=("$@")
[ ${#revs[@]} -gt 0 ] || revs=(ac03a27 main)
HERE=$(cd "$(dirname "$0")" && pwd)
TOP=$(git -C "$HERE" rev-parse --show-toplevel)
RUNS=${RUNS:-3}
STUDIES=${STUDIES:-readme default}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
exes=("$BUILD/shimmy")
names=(this)
for rev in "${revs[@]}"; do
  mkdir -p "$tmp/$rev"
  git -C "$TOP" archive "$rev" | tar -x -C "$tmp/$rev"
  cmake -S "$tmp/$rev" -B "$tmp/$rev/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$tmp/$rev/build" -j "$(nproc)" --target shimmy >/dev/null
  exes+=("$tmp/$rev/build/shimmy")
  names+=("$rev")
done
grid=(--sweep V=10:100:100 --sweep k=-60:0:100)
echo "# host: $(uname -srm), $(nproc) cpus, load $(cut -d' ' -f1-3 /proc/loadavg)"
for study in $STUDIES; do
  args=(limit-cycle "${grid[@]}")
  [ "$study" = readme ] && args+=(--start small --warm --polish --settle-tol 1e-3)
  echo "== $study: shimmy ${args[*]}"
  for r in $(seq "$RUNS"); do
    for i in "${!exes[@]}"; do
      /usr/bin/time -f "${names[$i]} %e %U %S" -o "$tmp/t" "${exes[$i]}" "${args[@]}" \
        --out "$tmp/map.csv" >/dev/null 2>&1
      cat "$tmp/t"
    done
  done | awk '{ w[$1] = w[$1] " " $2; c[$1] = c[$1] " " $3 + $4; n[$1]++; order[$1] = NR }
    function stat(s,   a, k, i, j, t) {
      k = split(s, a, " ")
      for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return sprintf("best %.2f s, median %.2f s", a[1], a[int((k + 1) / 2)])
    }
    END { for (b in n) printf "  %-10s wall %s   CPU %s   (wall:%s)\n", b, stat(w[b]), stat(c[b]), w[b] }'
done
