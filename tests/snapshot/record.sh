#!/usr/bin/env bash
# record.sh [REV]: build REV (default HEAD) in a temporary folder and write
# expected.sha256 from its outputs: for a change that is meant to change
# outputs (a fix, named in its commit). The commit recorded from is noted.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rev=${1:-HEAD}
top=$(git -C "$here" rev-parse --show-toplevel)
sha=$(git -C "$top" rev-parse "$rev")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git -C "$top" archive "$sha" | tar -x -C "$tmp"
cmake -S "$tmp" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/build" -j "$(nproc)" --target shimmy >/dev/null
{
  echo "# made by tests/snapshot/record.sh from commit $sha"
  bash "$here/run.sh" "$tmp/build/shimmy" "$tmp/out"
} >"$here/expected.sha256"
grep '^status' "$here/expected.sha256" >&2 || true
echo "record.sh: $(grep -vc '^#' "$here/expected.sha256") outputs recorded from $sha"
