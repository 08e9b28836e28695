#!/usr/bin/env bash
# Nothing a user owns is deleted or overwritten: a run removes
# only the files its folder's manifest lists, through every route a user
# takes (a rerun, --restart, --check, a study, 2 MPI ranks):
#  (a) a rerun keeps the user's notes.txt and paraview/state.pvsm beside
#      its files, says so, and still removes the earlier run's stale files
#      (the figures of scripts/figures.py among them);
#      so do --restart, a study (in its folder and in a run's) and 2 ranks;
#  (b) a folder of the user's (thesis.tex, src/, an old run in oldrun/)
#      and (c) a folder of runs with the user's summary.xlsx and figures/
#      are refused (exit 2) by the run and by --check, and left as they were;
#  (d) a user's file where the run would write is never overwritten: exit 2,
#      the file unchanged;
#  (e) an old run's file that cannot be removed (immutable): exit 2 before
#      anything is removed;
#  (f) --restart takes the lock before it reads the checkpoint: beside a
#      live run it is refused, exit 2 "in use";
#  (g) a file size limit: exit 3 naming the file, no partial file, every
#      file before it complete;
#  (h) a full disk (a 500 KiB tmpfs) under a checkpointed run: exit 3
#      before p4est would abort, no partial file, and the run resumes from
#      its last complete checkpoint on a disk with room;
#  (i) an immutable folder is refused by the run and by --check;
#  (j) --restart of a gmsh-route run whose .geo now includes a script
#      hidden in a .msh: refused before gmsh runs it, nothing written.
#   own_files.sh <suture> <mpiexec> <workdir> <source folder>
set -u
exe="$1"; mpiexec="$2"; work="$3"; src="$4"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# scene <file> <directory> <run name> <increments per stitch> [extra lines]
scene() {
  cat > "$1" <<EOF
subsection Stitches
  set Stitches inserted     = 2
  set Increments per stitch = $4
end
subsection Output
  set Directory = $2
  set Run name  = $3
  ${5:-}
end
${6:-}
EOF
}
# the user's files with their checksums, to compare
snapshot() { (cd "$1" && find . -type f ! -name '.suture-*' -print0 | sort -z | xargs -0 md5sum); }
user_files() {
  echo "my notes" > "$1/notes.txt"
  mkdir -p "$1/paraview"; echo "<state/>" > "$1/paraview/state.pvsm"
}
kept() {
  [ "$(cat "$1/notes.txt" 2> /dev/null)" = "my notes" ] &&
    [ "$(cat "$1/paraview/state.pvsm" 2> /dev/null)" = "<state/>" ] ||
    bad "$2: the user's files in $1 are gone or changed"
}

# (a) a rerun, shorter: the user's files stay, the stale VTU files go
scene long.prm runs own 2
scene short.prm runs own 1
"$exe" long.prm > a1.out 2>&1 || bad "(a) the first run failed: $(tail -3 a1.out)"
# the project's figure command lists what it writes with the run's files
/usr/bin/python3 "$src/scripts/figures.py" runs/own > fig.out 2>&1 ||
  bad "(a) figures.py failed: $(tail -3 fig.out)"
[ -f runs/own/figures/summary.json ] || bad "(a) figures.py wrote no summary"
user_files runs/own
"$exe" short.prm > a2.out 2>&1 || bad "(a) the rerun failed: $(tail -3 a2.out)"
kept runs/own "(a) rerun"
[ -e runs/own/figures ] && bad "(a) the rerun kept the earlier run's figures (stale)"
grep -q "keeps 2 entries that no run wrote (notes.txt, paraview/)" a2.out ||
  bad "(a) the rerun does not say which entries it keeps"
rows=$(grep -vc '^#' runs/own/increments.txt)
vtus=$(ls runs/own/solution-*.vtu | wc -l)
[ "$vtus" -eq "$rows" ] || bad "(a) $vtus VTU files for $rows rows: stale files stayed"
echo "(a) rerun: kept notes.txt and paraview/, $vtus VTU files for $rows rows"

# --restart (from the last checkpoint of a finished run)
scene ckpt.prm runs ckpt 1 "set Checkpoint every = 1"
"$exe" ckpt.prm > r1.out 2>&1 || bad "(a) the checkpointed run failed: $(tail -3 r1.out)"
user_files runs/ckpt
"$exe" --restart ckpt.prm > r2.out 2>&1 || bad "(a) --restart failed: $(tail -3 r2.out)"
kept runs/ckpt "(a) --restart"

# 2 MPI ranks
scene mpi.prm runs mpi 1
$mpiexec -np 2 --allow-run-as-root --oversubscribe "$exe" mpi.prm > m1.out 2>&1 ||
  bad "(a) the 2-rank run failed: $(tail -3 m1.out)"
user_files runs/mpi
$mpiexec -np 2 --allow-run-as-root --oversubscribe "$exe" mpi.prm > m2.out 2>&1 ||
  bad "(a) the 2-rank rerun failed: $(tail -3 m2.out)"
kept runs/mpi "(a) 2 ranks"
[ "$(ls runs/mpi/solution_*.vtu | wc -l)" -eq 6 ] ||
  bad "(a) 2 ranks: $(ls runs/mpi/solution_*.vtu | wc -l) pieces, expected 2 x 3"

# a study: its folder and one of its runs' folders
scene study.prm runs study 1 "" "subsection Sequence study
  set Orders = bottom_up; top_down
end"
"$exe" study.prm > s1.out 2>&1 || bad "(a) the study failed: $(tail -3 s1.out)"
sub=$(find runs/study -mindepth 1 -maxdepth 1 -type d | head -1)
user_files runs/study
user_files "$sub"
"$exe" study.prm > s2.out 2>&1 || bad "(a) the study's rerun failed: $(tail -3 s2.out)"
kept runs/study "(a) study"
kept "$sub" "(a) study run $sub"

# (b) a folder of the user's, and (c) a folder of runs with the user's files
mkdir -p proj/src proj/oldrun
echo '\documentclass{article}' > proj/thesis.tex
echo 'print(1)' > proj/src/model.py
cp runs/own/parameters.prm proj/oldrun/parameters.prm
scene proj.prm . proj 1
mkdir -p output/figures
cp -r runs/own output/
echo "xlsx" > output/summary.xlsx; echo "png" > output/figures/f.png
scene output.prm . output 1
for case in proj output; do
  before=$(snapshot "$case")
  for mode in run check; do
    args=("$case.prm"); [ $mode = check ] && args=(--check "$case.prm")
    "$exe" "${args[@]}" > "$case.$mode.out" 2>&1
    rc=$?
    [ $rc -eq 2 ] || bad "($case, $mode) exit $rc, expected 2"
    grep -q "holds files that no run of this program wrote" "$case.$mode.out" ||
      bad "($case, $mode) the refusal does not say why: $(tail -2 "$case.$mode.out")"
  done
  [ "$before" = "$(snapshot "$case")" ] || bad "($case) files changed"
done
echo "(b, c) a user's folder and a folder of runs: refused by the run and --check, untouched"

# (d) a user's file where the run would write
"$exe" short.prm > d1.out 2>&1 || bad "(d) the run failed"
echo "mine" > runs/own/solution-0004.vtu
"$exe" long.prm > d2.out 2>&1
rc=$?
[ $rc -eq 2 ] || bad "(d) exit $rc, expected 2"
grep -q "holds 'solution-0004.vtu', which this run would write, but no run wrote it" d2.out ||
  bad "(d) the refusal does not name the file: $(tail -2 d2.out)"
[ "$(cat runs/own/solution-0004.vtu)" = "mine" ] || bad "(d) the user's file was overwritten"
rm runs/own/solution-0004.vtu

# (e) an old run's file that cannot be removed
"$exe" short.prm > e1.out 2>&1 || bad "(e) the run failed"
if chattr +i runs/own/solution-0001.vtu 2> /dev/null; then
  before=$(ls -a runs/own)
  "$exe" short.prm > e2.out 2>&1
  rc=$?
  chattr -i runs/own/solution-0001.vtu
  [ $rc -eq 2 ] || bad "(e) exit $rc, expected 2"
  grep -q "holds 'solution-0001.vtu', which an earlier run wrote and this run cannot remove" e2.out ||
    bad "(e) the refusal does not name the file: $(tail -2 e2.out)"
  [ "$before" = "$(ls -a runs/own)" ] || bad "(e) files were removed"
else
  bad "(e) chattr +i is not available here: the case cannot be run"
fi

# (f) --restart beside a live run
scene live.prm runs live 6 "set Checkpoint every = 1"
"$exe" live.prm > f1.out 2>&1 &
pid=$!
while kill -0 $pid 2> /dev/null && [ ! -f runs/live/checkpoint ]; do sleep 0.05; done
kill -0 $pid 2> /dev/null || bad "(f) the live run ended before the restart started"
"$exe" --restart live.prm > f2.out 2>&1
rc=$?
[ $rc -eq 2 ] || bad "(f) the restart beside a live run exits $rc, expected 2"
grep -q "is in use by another live run (pid $pid)" f2.out ||
  bad "(f) the restart does not say the folder is in use: $(tail -2 f2.out)"
wait $pid || bad "(f) the live run failed"

# (g) a file size limit of 100 KiB: solution-0000.vtu (30 KB) fits, the
# next (about 320 KB) does not
scene full.prm runs full 1
(ulimit -f 100; "$exe" full.prm > g.out 2>&1)
rc=$?
[ $rc -eq 3 ] || bad "(g) exit $rc, expected 3"
grep -q "Write failed: 'runs/full/solution-0001.vtu' cannot be written (File too large" g.out ||
  bad "(g) the message does not name the file: $(tail -2 g.out)"
ls runs/full/*.tmp > /dev/null 2>&1 && bad "(g) a partial file is left: $(ls runs/full/*.tmp)"
[ -f runs/full/solution-0001.vtu ] && bad "(g) the file that failed exists"
tail -c 12 runs/full/solution-0000.vtu | grep -q "</VTKFile>" || bad "(g) solution-0000.vtu is incomplete"
grep -q 'file="solution-0000.vtu"' runs/full/solution.pvd || bad "(g) the series lacks increment 0"

# (h) a full disk under a checkpointed run
scene disk.prm disk full 3 "set Checkpoint every = 1"
mkdir -p small && ln -s small disk
if mount -t tmpfs -o size=500k tmpfs small; then
  "$exe" disk.prm > h1.out 2>&1
  rc=$?
  [ $rc -eq 3 ] || bad "(h) exit $rc on a full disk, expected 3"
  grep -q "Write failed: " h1.out || bad "(h) the failure does not say what: $(tail -2 h1.out)"
  ls small/full/*.tmp > /dev/null 2>&1 && bad "(h) a partial file is left: $(ls small/full/*.tmp)"
  cp -a small/full full_copy
  umount small
  rm disk && mkdir disk && mv full_copy disk/full
  "$exe" --restart disk.prm > h2.out 2>&1 || bad "(h) the restart on a disk with room failed: $(tail -3 h2.out)"
  grep -q "Restarted from the checkpoint of increment [1-9]" h2.out ||
    bad "(h) the restart did not resume from a checkpoint: $(grep -i restart h2.out)"
  [ "$(grep -vc '^#' disk/full/increments.txt)" -eq 7 ] || bad "(h) the resumed run has not all 7 rows"
  echo "(h) $(grep 'Write failed' h1.out | cut -c1-90)...; $(grep Restarted h2.out)"
else
  bad "(h) no tmpfs could be mounted (this test needs root)"
fi

# (i) an immutable folder
mkdir -p runs/frozen
if chattr +i runs/frozen 2> /dev/null; then
  scene frozen.prm runs frozen 1
  for mode in run check; do
    args=(frozen.prm); [ $mode = check ] && args=(--check frozen.prm)
    "$exe" "${args[@]}" > "i.$mode.out" 2>&1
    rc=$?
    [ $rc -eq 2 ] || bad "(i, $mode) exit $rc for an immutable folder, expected 2"
    grep -q "output folder 'runs/frozen'.* is not writable" "i.$mode.out" ||
      bad "(i, $mode) the refusal does not say why: $(tail -2 "i.$mode.out")"
  done
  chattr -i runs/frozen
else
  bad "(i) chattr +i is not available here: the case cannot be run"
fi

# (j) --restart of a run whose .geo now hides a script
cp "$src/parameters/v_wound.geo" mine.geo
cp "$src/tests/input/hostile/script.msh" script.msh
scene geo.prm runs geo 1 "set Checkpoint every = 1" "subsection Mesh
  set Generator          = gmsh
  set Gmsh geometry file = mine.geo
end"
"$exe" geo.prm > j1.out 2>&1 || bad "(j) the gmsh-route run failed: $(tail -3 j1.out)"
echo 'Include "script.msh";' >> mine.geo
# the log records the refused restart; every other file stays as it was
before=$(snapshot runs/geo | grep -v ' ./log.txt$')
"$exe" --restart geo.prm > j2.out 2>&1
rc=$?
[ $rc -eq 2 ] || bad "(j) the restart exits $rc, expected 2"
grep -q "script.msh', which it reads: a Printf into a file" j2.out ||
  bad "(j) the restart does not refuse the hidden script: $(tail -2 j2.out)"
[ -e victim.txt ] && bad "(j) the hidden script ran: victim.txt written"
[ "$before" = "$(snapshot runs/geo | grep -v ' ./log.txt$')" ] || bad "(j) the run's files changed"

[ $fail -eq 0 ] && echo "PASS"
exit $fail
