#!/usr/bin/env bash
# Fails if any C++ file differs from clang-format 14 with the project's
# .clang-format.  Fix with:  bash scripts/check_format.sh --fix
set -eu
top="$(cd "$(dirname "$0")/.." && pwd)"
cd "$top"
cf=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$cf" ] || { echo "clang-format (14) not found: apt-get install -y clang-format" >&2; exit 1; }
"$cf" --version | grep -q "version 14" \
  || { echo "clang-format 14 expected, found: $("$cf" --version)" >&2; exit 1; }
files=$(git ls-files --cached --others --exclude-standard '*.cc' '*.h' 2>/dev/null || find source include tests -name '*.cc' -o -name '*.h')
if [ "${1:-}" = "--fix" ]; then
  "$cf" -i $files
  exit 0
fi
bad=0
for f in $files; do
  if ! "$cf" "$f" | cmp -s - "$f"; then
    echo "not formatted: $f" >&2; bad=1
  fi
done
[ $bad -eq 0 ] || { echo "run: bash scripts/check_format.sh --fix" >&2; exit 1; }
echo "format check: $(echo $files | wc -w) files clean"
