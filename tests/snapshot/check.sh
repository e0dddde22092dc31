#!/usr/bin/env bash
# check.sh SHIMMY: every output of the snapshot set (commands.txt) against
# expected.sha256: the same bytes, '#' provenance lines aside, and the same
# exit statuses. Lists each command whose outputs changed.
set -u
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash "$here/run.sh" "$1" "$tmp/out" >"$tmp/got.sha256"
grep -v '^#' "$here/expected.sha256" >"$tmp/want.sha256"
if cmp -s "$tmp/want.sha256" "$tmp/got.sha256"; then
  echo "snapshot: $(grep -c . "$tmp/got.sha256") outputs as recorded"
  echo "1 passed, 0 failed"
  exit 0
fi
echo "snapshot: outputs differ from expected.sha256 (- expected, + now):"
diff "$tmp/want.sha256" "$tmp/got.sha256" | grep '^[<>]' | sed 's/^</-/; s/^>/+/'
ids=$(diff "$tmp/want.sha256" "$tmp/got.sha256" | grep '^[<>]' | grep -oE '  [0-9]+' | tr -d ' ' | sort -u)
echo "the commands (line numbers among commands.txt's commands):"
grep -v -e '^#' -e '^$' "$here/commands.txt" | nl -w2 -s' ' -n rz | grep -E "^($(echo $ids | tr ' ' '|')) "
echo "0 passed, 1 failed"
exit 1
