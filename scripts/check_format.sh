#!/usr/bin/env bash
# Checks that the C++ sources are formatted by .clang-format (clang-format 14, Debian 12's
# clang-format-14): lists every file that is not and exits non-zero, changing nothing.
#   scripts/check_format.sh [files or folders ...]   (default: include tests examples benchmarks)
#   CLANG_FORMAT=clang-format-15 scripts/check_format.sh    another clang-format
# To format a file: clang-format-14 -i FILE.
set -uo pipefail
cd "$(dirname "$0")/.."
cf=${CLANG_FORMAT:-}
if [ -z "$cf" ]; then
  for c in clang-format-14 clang-format; do command -v "$c" >/dev/null && { cf=$c; break; }; done
fi
[ -n "$cf" ] || { echo "check_format: clang-format not found (apt-get install clang-format-14)" >&2; exit 2; }
[ $# -gt 0 ] || set -- include tests examples benchmarks
mapfile -t files < <(git ls-files -- "$@" | grep -E '\.(hpp|cpp|cu|cuh|h)$')
bad=()
for f in "${files[@]}"; do
  "$cf" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not formatted ($("$cf" --version | sed 's/.*version //')):"
  printf '  %s\n' "${bad[@]}"
  echo "format them with: $cf -i FILE ..."
  exit 1
fi
echo "check_format: ok (${#files[@]} files)"
