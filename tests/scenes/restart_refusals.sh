#!/usr/bin/env bash
# A checkpoint is untrusted input.  Runs <file.prm> (a gmsh scene that
# writes checkpoints) to its end, then damages its checkpoint in each of the
# ways below and requires `suture --restart` to refuse every one: exit 2, a
# message naming the checkpoint (or the changed gmsh file) and what does not
# match, and the run's files untouched.  A restart of the undamaged
# checkpoint must still work (the refusals are not a broken reader).
#   restart_refusals.sh <suture> <workdir> <file.prm> <file.geo> <run dir>
set -u
exe="$1"; work="$2"; prm="$3"; geo="$4"; run="$5"
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
cp "$prm" scene.prm; cp "$geo" scene.geo
fail=0
"$exe" scene.prm > stdout 2> stderr ||
  { echo "FAIL: the run failed"; cat stderr; exit 1; }
cp -a "$run" pristine
checkpoint="$run/checkpoint"
sums() { md5sum "$run/increments.txt" "$run/parameters.prm" "$run/solution.pvd"; }

# flip bit 0 of the byte at <offset> (negative: from the end) of <file>
flip() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys
path, at = sys.argv[1], int(sys.argv[2])
data = bytearray(open(path, "rb").read())
data[at] ^= 1
open(path, "wb").write(data)
PY
}

# expect_refusal <label> <fragment>...: restart, exit 2, the fragments in
# stderr, the run's files unchanged; then the pristine run is put back
expect_refusal() {
  local label="$1"; shift
  local before; before=$(sums)
  "$exe" --restart scene.prm > r_stdout 2> r_stderr
  local rc=$?
  [ $rc -eq 2 ] || { echo "FAIL ($label): exit $rc, expected 2"; cat r_stderr; fail=1; }
  for f in "$@"; do
    grep -qF -- "$f" r_stderr || { echo "FAIL ($label): no '$f' in:"; cat r_stderr; fail=1; }
  done
  [ "$before" = "$(sums)" ] || { echo "FAIL ($label): the refused restart changed the run"; fail=1; }
  echo "--- $label: $(head -c 400 r_stderr)"
  rm -rf "$run"; cp -a pristine "$run"; cp "$geo" scene.geo
}

# the archive's payload: a byte in its middle (e.g. the increment counter
# or the table) and its last byte (the series records)
size=$(stat -c %s "$checkpoint")
flip "$checkpoint" $((size / 2));  expect_refusal "archive byte" "$checkpoint" "is corrupt" "checksum"
flip "$checkpoint" -1;             expect_refusal "last byte" "$checkpoint" "is corrupt"
# the header's size field, and a truncated file
sed -i '2s/^\([0-9]*\)/\19/' "$checkpoint"; expect_refusal "header size" "$checkpoint" "is corrupt"
head -c $((size - 100)) pristine/checkpoint > "$checkpoint"; expect_refusal "truncated" "$checkpoint" "is corrupt"
sed -i '1s/[0-9]*$/0/' "$checkpoint";   expect_refusal "version line" "$checkpoint" "not a checkpoint of this program version"
# the p4est mesh files (the displacement and the insertion states live in
# the _fixed.data file): a flipped byte, a missing file
data=$(ls "$run"/checkpoint-*.mesh_fixed.data)
flip "$data" $(( $(stat -c %s "$data") / 2 )); expect_refusal "field data" "$checkpoint" "does not match its mesh files"
rm "$run"/checkpoint-*.mesh.info;  expect_refusal "missing mesh file" "does not match its mesh files"
# the mesh input: the same parameters, another .geo (smoothing moves nodes)
echo 'Mesh.Smoothing = 2;' >> scene.geo; expect_refusal "changed .geo" "scene.geo" "its contents changed since"

# the undamaged checkpoint restarts (from the last increment: nothing to do)
"$exe" --restart scene.prm > r_stdout 2> r_stderr ||
  { echo "FAIL: the pristine checkpoint does not restart:"; cat r_stderr; fail=1; }
grep -q "^Restarted from the checkpoint of increment" r_stdout ||
  { echo "FAIL: no restart line"; fail=1; }
[ $fail -eq 0 ] && echo "PASS"
exit $fail
