"""A benchmark's work folder removes only the files it listed itself
(benchmarks/scene_runs.py, WorkFolder): a folder made by somebody else is
refused and left as it was; a benchmark's earlier run loses exactly its
own files, and a user's notes, the program's run folders and any name in
the list that points outside the folder are kept.
  benchmark_work_folder.py <source dir> <scratch dir>"""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "benchmarks"))
import scene_runs  # noqa: E402

scratch = os.path.abspath(sys.argv[2])
shutil.rmtree(scratch, ignore_errors=True)  # the test's own scratch folder
os.makedirs(scratch)
failures = []


def check(condition, what):
    print(("ok:     " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


# a folder with a user's file and no manifest is refused, untouched
mine = os.path.join(scratch, "mine")
os.makedirs(mine)
open(os.path.join(mine, "results.md"), "w").write("my results\n")
try:
    scene_runs.WorkFolder(mine)
    check(False, "a folder without a manifest is refused")
except SystemExit as e:
    check("--work = " in str(e) and "no .benchmark-manifest" in str(e),
          "the refusal names --work and the missing manifest: " + str(e))
check(open(os.path.join(mine, "results.md")).read() == "my results\n",
      "the user's file is unchanged")

# a new folder, then a second benchmark run in it
work = os.path.join(scratch, "work")
first = scene_runs.WorkFolder(work)
first.write("results.md", "first\n")
first.write("run.log", "log\n")
os.makedirs(os.path.join(work, "run"))  # the program's run folder
open(os.path.join(work, "run", "log.txt"), "w").write("program\n")
open(os.path.join(work, "notes.txt"), "w").write("a user's note\n")
open(os.path.join(scratch, "outside.txt"), "w").write("outside\n")
with open(os.path.join(work, scene_runs.MANIFEST), "a") as f:
    f.write("../outside.txt\nrun\n")  # names the folder may not remove
second = scene_runs.WorkFolder(work)
check(not os.path.exists(os.path.join(work, "results.md")) and
      not os.path.exists(os.path.join(work, "run.log")),
      "the earlier run's listed files are removed")
check(os.path.isfile(os.path.join(work, "notes.txt")),
      "an unlisted file is kept")
check(os.path.isfile(os.path.join(work, "run", "log.txt")),
      "a listed folder (the program's run folder) is kept")
check(os.path.isfile(os.path.join(scratch, "outside.txt")),
      "a listed name outside the folder is kept")
second.write("results.md", "second\n")
check(open(os.path.join(work, scene_runs.MANIFEST)).read() == "results.md\n",
      "the manifest lists this run's files only")
sys.exit(1 if failures else 0)
