#!/usr/bin/env bash
# A run owns its folder:
#  (1) a second live run into the same folder is refused (exit 2, naming the
#      holder's pid) and leaves the first run's files alone;
#  (2) a rerun with fewer increments leaves none of the first run's files
#      (no stale solution-NNNN.vtu beside the new .pvd);
#  (3) log.txt holds everything the console showed (stdout and stderr,
#      warnings included), line for line.
#   run_folder.sh <suture> <workdir> <file.prm>
set -u
exe="$1"; work="$2"; prm="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail=0
run=runs/folder
sed 's/@INCREMENTS@/4/' "$prm" > long.prm
sed 's/@INCREMENTS@/1/' "$prm" > short.prm

# (1) the lock: start a run, wait for its folder, start a second one
"$exe" long.prm > first_stdout 2> first_stderr &
pid=$!
while kill -0 "$pid" 2> /dev/null && [ ! -s "$run/increments.txt" ]; do sleep 0.02; done
kill -0 "$pid" 2> /dev/null || { echo "FAIL: the first run ended before the second started"; fail=1; }
"$exe" long.prm > second_stdout 2> second_stderr
rc=$?
[ $rc -eq 2 ] || { echo "FAIL: the second live run exits $rc, expected 2"; fail=1; }
grep -q "is in use by another live run (pid $pid)" second_stderr ||
  { echo "FAIL: the refusal does not name the holder (pid $pid):"; cat second_stderr; fail=1; }
echo "--- second run: $(cat second_stderr)"
wait "$pid" || { echo "FAIL: the first run failed"; cat first_stderr; fail=1; }
long_rows=$(grep -vc '^#' "$run/increments.txt")
long_vtu=$(ls "$run"/solution-*.vtu | wc -l)
[ "$long_vtu" -eq "$long_rows" ] || { echo "FAIL: $long_vtu VTU files for $long_rows rows"; fail=1; }

# (3) the log is the console
cat first_stdout first_stderr | sort > console.sorted
sort "$run/log.txt" > log.sorted
diff console.sorted log.sorted > /dev/null ||
  { echo "FAIL: log.txt is not the console:"; diff console.sorted log.sorted | head; fail=1; }
grep -q "^Warning:" "$run/log.txt" || { echo "FAIL: the log has no warning"; fail=1; }

# (2) a shorter rerun: only its own files remain
"$exe" short.prm > stdout 2> stderr || { echo "FAIL: the rerun failed"; cat stderr; fail=1; }
short_rows=$(grep -vc '^#' "$run/increments.txt")
short_vtu=$(ls "$run"/solution-*.vtu | wc -l)
listed=$(grep -c 'file=' "$run/solution.pvd")
[ "$short_rows" -lt "$long_rows" ] || { echo "FAIL: the rerun is not shorter"; fail=1; }
[ "$short_vtu" -eq "$short_rows" ] && [ "$listed" -eq "$short_rows" ] ||
  { echo "FAIL: $short_vtu VTU files, $listed in the .pvd, for $short_rows rows"; fail=1; }
echo "first run: $long_rows rows, $long_vtu VTU; rerun: $short_rows rows, $short_vtu VTU"
[ $fail -eq 0 ] && echo "PASS"
exit $fail
