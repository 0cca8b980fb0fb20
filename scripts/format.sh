#!/usr/bin/env bash
# The project's C++ style (.clang-format, clang-format 14 of Debian 12) on every tracked source.
#   bash scripts/format.sh            format every .h/.cc in place
#   bash scripts/format.sh --check    list the files that differ from the style; exit 1 if any
#   bash scripts/format.sh FILES...   format only these
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format > /dev/null || { echo "format.sh: clang-format is missing (scripts/install_dependencies.sh)" >&2; exit 2; }
check=false
if [ "${1:-}" = "--check" ]; then check=true; shift; fi
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files '*.h' '*.cc'); fi
if ! $check; then
  clang-format --style=file -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! clang-format --style=file "$f" | cmp -s - "$f"; then
    echo "format.sh: $f differs from .clang-format (bash scripts/format.sh $f)"
    bad=1
  fi
done
[ $bad -eq 0 ] && echo "format.sh: ${#files[@]} files follow .clang-format"
exit $bad
