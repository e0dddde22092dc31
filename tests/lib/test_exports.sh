#!/usr/bin/env bash
# test_exports.sh: libshimmy.so exports the public API and nothing else.
#   bash tests/lib/test_exports.sh path/to/libshimmy.so include/shimmy VERSION
# Every dynamic symbol the library defines must be an shm_ name declared in a
# public header; the headers' functions must all be there (none lost to the
# version script); a few internal functions known to exist in src/ must not
# be exported; the soname is libshimmy.so.MAJOR.
set -euo pipefail
lib=$1 headers=$2 version=$3
pass=0 fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }

mapfile -t exported < <(nm -D --defined-only "$lib" | awk '{print $3}' | sort)
exported_list=$(printf '%s\n' "${exported[@]}")
[ ${#exported[@]} -gt 0 ] && ok || bad "no symbol exported"
for s in "${exported[@]}"; do
  case "$s" in shm_*) ok ;; *) bad "exported symbol '$s' is not shm_" ; continue ;; esac
  grep -qw -- "$s" "$headers"/*.h && ok || bad "exported symbol '$s' is declared in no public header"
done

# The functions the public headers declare (a name followed by '(' outside
# comments), all exported, less the static inline functions they define.
code=$(perl -0777 -pe 's{/\*.*?\*/}{}gs; s{//[^\n]*}{}g' "$headers"/*.h)
mapfile -t inline < <(grep -oE 'static inline [^(]*\bshm_[a-z0-9_]+\(' <<<"$code" |
                      grep -oE 'shm_[a-z0-9_]+' | sort -u)
mapfile -t declared < <(grep -oE '\bshm_[a-z0-9_]+[[:space:]]*\(' <<<"$code" |
                        sed -E 's/[[:space:]]*\($//' | sort -u |
                        grep -vxF -f <(printf '%s\n' "${inline[@]}" 'no inline function'))
[ ${#inline[@]} -gt 0 ] && [ ${#declared[@]} -gt 100 ] && ok || bad "parsing the headers: ${#inline[@]} inline, ${#declared[@]} declared"
for s in "${declared[@]}"; do
  grep -qx -- "$s" <<<"$exported_list" && ok || bad "public function '$s' is not exported"
done

# Internal functions of src/ (static in no file, so present in the objects): hidden.
all=$(nm --defined-only "$lib" | awk '{print $3}')
for s in shm_rk_step shm_progress_begin shm_study_check_si bnd_scan lnd_rhs; do
  grep -qx -- "$s" <<<"$all" && ok || bad "'$s' is not in the library at all: choose another internal function"
  grep -qx -- "$s" <<<"$exported_list" && bad "internal '$s' is exported" || ok
done

soname=$(readelf -d "$lib" | sed -nE 's/.*\(SONAME\).*\[(.*)\]/\1/p')
[ "$soname" = "libshimmy.so.${version%%.*}" ] && ok || bad "soname '$soname', expected libshimmy.so.${version%%.*}"

echo "test_exports: ${#exported[@]} symbols exported; $pass passed, $fail failed"
[ $fail -eq 0 ]
