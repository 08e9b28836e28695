#!/usr/bin/env bash
# Bad input must be refused: run `suture` on a parameter file in an empty
# folder and require (1) exit code 2, (2) a message on stderr containing every
# expected fragment (the entry, the value, what is allowed), (3) no file
# written (only the files the case itself placed there beforehand).
#   expect_error.sh <suture> <workdir> [--restart|--check] <file.prm|-> <fragment>...
#                   [-- setup]
# With SUTURE_MPIEXEC set, the program runs on 2 MPI ranks.
set -u
exe="$1"; work="$2"; shift 2
args=("$1"); shift
case "${args[0]}" in --restart|--check) args+=("$1"); shift ;; esac
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fragments=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do fragments+=("$1"); shift; done
[ "${1:-}" = "--" ] && { shift; eval "$*"; }
before=$(find . | sort)
launch=()
[ -n "${SUTURE_MPIEXEC:-}" ] && launch=("$SUTURE_MPIEXEC" -np 2 --allow-run-as-root --oversubscribe)
"${launch[@]}" "$exe" "${args[@]}" > stdout 2> stderr
rc=$?
after=$(find . -path ./stdout -prune -o -path ./stderr -prune -o -print | sort)
fail=0
[ $rc -eq 2 ] || { echo "FAIL: exit code $rc, expected 2"; fail=1; }
for f in "${fragments[@]}"; do
  grep -qF -- "$f" stderr || { echo "FAIL: stderr lacks: $f"; fail=1; }
done
[ "$before" = "$after" ] || { echo "FAIL: files were written:"; diff <(echo "$before") <(echo "$after"); fail=1; }
[ -s stdout ] && [ "$(grep -c . stdout)" -gt 0 ] && grep -q "Writing to" stdout && { echo "FAIL: claims to write output"; fail=1; }
echo "--- stderr:"; cat stderr
[ $fail -eq 0 ] && echo "PASS"
exit $fail
