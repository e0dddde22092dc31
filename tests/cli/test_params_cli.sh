#!/usr/bin/env bash
# CLI: models, params, and every bad-input case of the parameter layer.
. "$(dirname "$0")/lib.sh"

expect_status 0 "help" -- "$SHIMMY" --help
expect_contains "$TMP/stdout" "simulate" "help lists commands"
expect_status 0 "version" -- "$SHIMMY" --version
expect_status 2 "no command" -- "$SHIMMY"
expect_error "unknown command 'frobnicate'" "unknown command" -- "$SHIMMY" frobnicate

expect_status 0 "models" -- "$SHIMMY" models --out "$TMP/models.csv"
expect_contains "$TMP/models.csv" "name,states,params,description" "models header"
expect_contains "$TMP/models.csv" "somieski,3," "somieski listed"

expect_status 0 "params" -- "$SHIMMY" params --out "$TMP/p.csv"
expect_contains "$TMP/p.csv" "name,value,unit,source,range,symbol,description" "params header"
expect_contains "$TMP/p.csv" "kappa,-270,N m^2/rad,derived" "kappa derived from Table 1"
expect_contains "$TMP/p.csv" "delta,5,deg,default" "delta in degrees"

# INI, then --set on top; kappa follows Fz.
cat >"$TMP/gear.ini" <<'INI'
[parameters]
Fz = 13500
k = -20
INI
expect_status 0 "params file + set" -- "$SHIMMY" params --params "$TMP/gear.ini" --set k=-30 --out "$TMP/p2.csv"
expect_contains "$TMP/p2.csv" "k,-30,N m s/rad,--set" "set overrides file"
expect_contains "$TMP/p2.csv" "Fz,13500,N,$TMP/gear.ini:2" "file value with its line"
expect_contains "$TMP/p2.csv" "kappa,-405,N m^2/rad,derived" "kappa = -0.15 a^2 cFa Fz"

# Bad input: exit 2, a message naming it, nothing written.
expect_error "did you mean 'sigma'" "unknown name" -- "$SHIMMY" params --set sigmaa=0.3 --out "$TMP/x.csv"
expect_no_file "$TMP/x.csv" "unknown name"
expect_error "sigma must be > 0 (m)" "sigma <= 0" -- "$SHIMMY" params --set sigma=-0.3 --out "$TMP/x.csv"
expect_no_file "$TMP/x.csv" "sigma <= 0"
expect_error "V must be > 0" "V <= 0" -- "$SHIMMY" params --set V=0
expect_error "Iz must be > 0" "Iz <= 0" -- "$SHIMMY" params --set Iz=-1
expect_error "delta must be > 0" "delta <= 0" -- "$SHIMMY" params --set delta=0
expect_error "alpha_g must be > 0" "alpha_g <= 0" -- "$SHIMMY" params --set alpha_g=-1
expect_error "not a number" "not a number" -- "$SHIMMY" params --set k=ten
expect_error "not a finite number" "non-finite" -- "$SHIMMY" params --set k=inf
expect_error "not a finite number" "nan" -- "$SHIMMY" params --set k=nan
expect_error "expected NAME=VALUE" "no =" -- "$SHIMMY" params --set k
printf '[parameters]\nV = 50\nsigmo = 0.3\n' >"$TMP/bad.ini"
expect_error "bad.ini:3" "file: unknown name with line" -- "$SHIMMY" params --params "$TMP/bad.ini"
printf '[parameters]\nV = 50\njunk line\n' >"$TMP/bad2.ini"
expect_error "bad2.ini:3: malformed" "file: malformed line" -- "$SHIMMY" params --params "$TMP/bad2.ini"
expect_error "cannot open" "missing file" -- "$SHIMMY" params --params "$TMP/none.ini"
expect_error "unknown model" "unknown model" -- "$SHIMMY" params --model nosuch
expect_error "unknown option '--frob'" "unknown option" -- "$SHIMMY" params --frob
expect_error "needs a value" "missing value" -- "$SHIMMY" params --set
expect_error "does not exist or is not writable" "bad out folder" -- "$SHIMMY" params --out /nonexistent/dir/p.csv
expect_error "threads" "bad threads" -- "$SHIMMY" params --threads 0
finish
