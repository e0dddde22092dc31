#!/usr/bin/env bash
# static_exe.sh SHIMMY TESTS TWIN: the static shimmy (SHIMMY_STATIC_EXE) and
# its dynamic twin: no dynamic loader; a run that draws is handed to the twin
# (figure and CSV as the twin writes them), one that does not never starts
# it; a missing or wrong twin is exit 2 with nothing written; OpenMP sweeps.
. "$(dirname "$0")/../cli/lib.sh"
TWIN="$3"

if command -v ldd >/dev/null; then
  if ldd "$SHIMMY" 2>&1 | grep -q "not a dynamic executable"; then ok; else
    bad "ldd $SHIMMY: $(ldd "$SHIMMY" 2>&1 | head -3)"
  fi
  if ldd "$TWIN" 2>&1 | grep -q "libc.so"; then ok; else bad "$TWIN is not dynamic"; fi
fi
expect_status 0 "--version" -- "$SHIMMY" --version
expect_contains "$TMP/stdout" "shimmy " "--version"

# No figure: the twin is not needed (a wrong SHIMMY_PLOT_EXE is never used).
expect_status 0 "simulate without a figure" -- env SHIMMY_PLOT_EXE=/nonexistent/shimmy-plot \
  "$SHIMMY" simulate --set k=-10 --init psi=0.01 --t-end 1 --out "$TMP/n.csv"
expect_status 0 "help without the twin" -- env SHIMMY_PLOT_EXE=/nonexistent/shimmy-plot \
  "$SHIMMY" simulate --help --plot "$TMP/h.svg"
expect_no_file "$TMP/h.svg" "--help with --plot"

# A figure: through the twin beside shimmy; the same CSV as without one.
expect_status 0 "simulate --plot" -- "$SHIMMY" simulate --set k=-10 --init psi=0.01 --t-end 1 \
  --out "$TMP/s.csv" --plot "$TMP/s.svg"
if [ -s "$TMP/s.svg" ] && grep -q "<svg" "$TMP/s.svg"; then ok; else bad "simulate --plot: no SVG"; fi
if cmp -s "$TMP/s.csv" "$TMP/n.csv"; then ok; else bad "simulate --plot: CSV differs from the run without"; fi
"$TWIN" simulate --set k=-10 --init psi=0.01 --t-end 1 --out "$TMP/t.csv" 2>/dev/null
if cmp -s "$TMP/t.csv" "$TMP/n.csv"; then ok; else bad "static and dynamic CSV differ"; fi

# The installed layout: bin/shimmy, libexec/shimmy/shimmy-plot.
mkdir -p "$TMP/inst/bin" "$TMP/inst/libexec/shimmy"
cp "$SHIMMY" "$TMP/inst/bin/shimmy"
cp "$TWIN" "$TMP/inst/libexec/shimmy/shimmy-plot"
expect_status 0 "installed layout" -- "$TMP/inst/bin/shimmy" eig --sweep V=5:85:9 \
  --out "$TMP/i.csv" --plot "$TMP/i.svg"
if [ -s "$TMP/i.svg" ]; then ok; else bad "installed layout: no SVG"; fi

# SHIMMY_PLOT_EXE names the twin; a missing one: exit 2, its path, nothing written.
expect_status 0 "SHIMMY_PLOT_EXE" -- env SHIMMY_PLOT_EXE="$TWIN" \
  "$SHIMMY" eig --sweep V=5:85:9 --out "$TMP/e.csv" --plot "$TMP/e.png"
if [ -s "$TMP/e.png" ]; then ok; else bad "SHIMMY_PLOT_EXE: no PNG"; fi
expect_error "SHIMMY_PLOT_EXE=/nonexistent/shimmy-plot: No such file" "missing twin" -- \
  env SHIMMY_PLOT_EXE=/nonexistent/shimmy-plot \
  "$SHIMMY" simulate --set k=-10 --out "$TMP/m.csv" --plot "$TMP/m.svg"
expect_no_file "$TMP/m.csv" "missing twin"
expect_no_file "$TMP/m.svg" "missing twin"
expect_error "No such file" "missing twin, report" -- env SHIMMY_PLOT_EXE=/nonexistent/shimmy-plot \
  "$SHIMMY" report --out "$TMP/rep"
expect_no_file "$TMP/rep" "missing twin, report"

# A static shimmy alone in its folder: the error names the twin it looked for.
mkdir -p "$TMP/alone"
cp "$SHIMMY" "$TMP/alone/shimmy"
expect_error "not found: $TMP/alone/shimmy-plot" "no twin beside" -- \
  "$TMP/alone/shimmy" boundary --x V=0:90 --y k=-60:10 --out "$TMP/b.csv" --plot "$TMP/b.svg"
expect_no_file "$TMP/b.csv" "no twin beside"
expect_no_file "$TMP/b.svg" "no twin beside"
# ... or a "twin" that is a static shimmy too: no endless re-exec.
expect_error "static shimmy too" "static twin" -- env SHIMMY_PLOT_EXE="$SHIMMY" \
  "$SHIMMY" simulate --out "$TMP/l.csv" --plot "$TMP/l.svg"
expect_no_file "$TMP/l.csv" "static twin"

# OpenMP in the static binary (libgomp.a): a 2-D sweep, the same numbers on
# 1 and 2 threads and as the twin's.
sweep=(eig --sweep V=5:85:81 --sweep e=-0.5:0.5:101)
expect_status 0 "sweep, 1 thread" -- "$SHIMMY" "${sweep[@]}" --threads 1 --out "$TMP/w1.csv"
expect_status 0 "sweep, 2 threads" -- "$SHIMMY" "${sweep[@]}" --threads 2 --out "$TMP/w2.csv"
expect_status 0 "sweep, twin" -- "$TWIN" "${sweep[@]}" --threads 2 --out "$TMP/w3.csv"
if cmp -s "$TMP/w1.csv" "$TMP/w2.csv"; then ok; else bad "sweep: 1 and 2 threads differ"; fi
if cmp -s "$TMP/w2.csv" "$TMP/w3.csv"; then ok; else bad "sweep: static and twin differ"; fi

finish
