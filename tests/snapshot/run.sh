#!/usr/bin/env bash
# run.sh SHIMMY OUTDIR: run every command of commands.txt with SHIMMY into
# OUTDIR/NN (NN the line's number among the commands), then print one line
# per output file: its sha256 with '#' lines removed, and its name. Reports
# write a folder: every CSV and SVG in it counts (index.html holds timings
# and is left out). A command that exits non-zero prints "status S  NN"
# before its files (a report with a failed run is still written).
set -u
shimmy=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") out=$2
here=$(cd "$(dirname "$0")" && pwd)
ex=$(cd "$here/../../examples" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
# From the examples folder, so that a parameter file's name (which the
# parameter table records) is the same wherever the tree is checked out.
cd "$ex"
n=0
while IFS= read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  n=$((n + 1))
  id=$(printf '%02d' "$n")
  line=${line//@EX@/.}
  plot=()
  if [[ "$line" == *' +plot' ]]; then
    line=${line% +plot}
    plot=(--plot "$out/$id.svg")
  fi
  read -r -a args <<<"$line"
  if [ "${args[0]}" = report ]; then
    dest="$out/$id"
  else
    dest="$out/$id.csv"
  fi
  OMP_NUM_THREADS=2 "$shimmy" "${args[@]}" --out "$dest" "${plot[@]}" >/dev/null 2>"$out/$id.err"
  status=$?
  [ "$status" -eq 0 ] || printf 'status %s  %s\n' "$status" "$id"
  for f in "$dest" "$dest"/*.csv "$dest"/*.svg "${plot[@]:1}"; do
    [ -f "$f" ] || continue
    printf '%s  %s\n' "$(grep -v '^#' "$f" | sha256sum | cut -d' ' -f1)" "${f#"$out"/}"
  done
done <"$here/commands.txt"
