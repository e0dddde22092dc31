#!/usr/bin/env bash
# CLI outputs against goldens at a numeric tolerance. Each golden is made
# independently of shimmy (the script that makes it is named), never by
# shimmy itself.
. "$(dirname "$0")/lib.sh"

# Eigenvalues over V, k = -10: tests/ref/eig_golden.py (characteristic
# polynomial of docs/model.md eq. 13, roots by Durand-Kerner in pure Python).
expect_status 0 "eig over V" -- "$SHIMMY" eig --set k=-10 --sweep V=5:85:17 --out "$TMP/eig.csv"
compare "$TMP/eig.csv" "$TESTS/cli/golden/eig_V_k-10.csv" 1e-9 "eig against the Python golden"
finish
