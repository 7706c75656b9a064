#!/usr/bin/env bash
# The tree's C++ layout is .clang-format's (clang-format 14, Debian's
# clang-format package).
#   tools/format.sh          reformat every tracked C++ file in place
#   tools/format.sh --check  change nothing; list the files that differ and fail
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
fmt=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$fmt" ]; then
  echo "format.sh: clang-format not found (apt-get install clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc' 2>/dev/null ||
                     find engine planning activities apps bench fuzz python tests \
                          \( -name '*.cpp' -o -name '*.h' \) -print)
case "${1:-}" in
  "") "$fmt" -i --style=file "${files[@]}" ;;
  --check)
    # One call for the whole tree; each difference is reported as file:line:col.
    if ! out=$("$fmt" --style=file --dry-run -Werror "${files[@]}" 2>&1); then
      printf 'format.sh: not in .clang-format layout (run tools/format.sh):\n' >&2
      grep -oE '^[^:]+:[0-9]+:[0-9]+: error' <<<"$out" | cut -d: -f1 | sort -u | sed 's/^/  /' >&2
      exit 1
    fi
    echo "format.sh: ${#files[@]} files in .clang-format layout" ;;
  *) echo "format.sh: unknown argument '$1' (use --check or nothing)" >&2; exit 2 ;;
esac
