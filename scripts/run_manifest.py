"""The run folder's manifest (.suture-manifest, see include/suture/io/run_folder.h)
for the project's own scripts: a file they write into a run folder (the
figures, a study's plot) is listed there like the run's own files, so that the
next fresh run of the folder removes it with them instead of keeping a stale
figure beside new results."""
import os

MANIFEST = ".suture-manifest"


def record(path):
    """List `path` (a file about to be written, or a folder, which is listed
    with a trailing /) in the manifest of the run folder that holds it, if
    any; every folder between them is listed too."""
    path = os.path.abspath(path)
    folder = os.path.dirname(path)
    while True:
        manifest = os.path.join(folder, MANIFEST)
        if os.path.isfile(manifest):
            break
        parent = os.path.dirname(folder)
        if parent == folder:
            return
        folder = parent
    with open(manifest) as f:
        listed = set(line.rstrip("\n") for line in f)
    entries = []
    p = path
    while p != folder:
        rel = os.path.relpath(p, folder).replace(os.sep, "/")
        entries.append(rel + "/" if os.path.isdir(p) else rel)
        p = os.path.dirname(p)
    with open(manifest, "a") as f:
        for rel in reversed(entries):
            if rel not in listed:
                f.write(rel + "\n")
