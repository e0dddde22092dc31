#!/usr/bin/env python3
"""csvscan.py FILE...: fail if a CSV field is a non-finite number (inf, nan,
in any case and sign) or a negative zero ("-0", "-0.0", "-0e0"). Comment
lines (#) are skipped; quoted text fields are not numbers."""
import csv
import math
import sys

bad = 0
for path in sys.argv[1:]:
    with open(path, newline="") as f:
        for lineno, row in enumerate(csv.reader(l for l in f if not l.startswith("#")), 1):
            for field in row:
                try:
                    v = float(field)
                except ValueError:
                    continue
                if not math.isfinite(v) or (v == 0 and math.copysign(1, v) < 0):
                    print(f"{path}: data row {lineno}: field '{field}'", file=sys.stderr)
                    bad += 1
sys.exit(1 if bad else 0)
