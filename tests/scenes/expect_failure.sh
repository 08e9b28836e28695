#!/usr/bin/env bash
# A run whose increment cannot be solved must stop clearly and keep its
# converged work: run `suture` on the case in an empty folder and require
# (1) exit code 3, (2) stderr naming the failed increment, the load and the
# reason (the given fragments), (3) the table and the VTU series holding
# exactly the increments 0..<last converged> and nothing after them.
#   expect_failure.sh <suture> <workdir> <file.prm> <run dir> <last> <fragment>...
set -u
exe="$1"; work="$2"; prm="$3"; run="$4"; last="$5"; shift 5
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
"$exe" "$prm" > stdout 2> stderr
rc=$?
fail=0
[ $rc -eq 3 ] || { echo "FAIL: exit code $rc, expected 3"; fail=1; }
for f in "$@"; do
  grep -qF -- "$f" stderr || { echo "FAIL: stderr lacks: $f"; fail=1; }
done
rows=$(grep -vc '^#' "$run/increments.txt")
[ "$rows" -eq $((last + 1)) ] || { echo "FAIL: table has $rows rows, expected $((last + 1))"; fail=1; }
for i in $(seq 0 "$last"); do
  f=$(printf '%s/solution-%04d.vtu' "$run" "$i")
  [ -s "$f" ] || { echo "FAIL: $f missing"; fail=1; }
done
f=$(printf '%s/solution-%04d.vtu' "$run" $((last + 1)))
[ -e "$f" ] && { echo "FAIL: $f written for an increment that did not converge"; fail=1; }
n=$(grep -c '<DataSet' "$run/solution.pvd")
[ "$n" -eq $((last + 1)) ] || { echo "FAIL: solution.pvd lists $n files"; fail=1; }
echo "--- stderr:"; cat stderr
[ $fail -eq 0 ] && echo "PASS"
exit $fail
