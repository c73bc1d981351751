#!/usr/bin/env bash
# Checks that every C++ file in the repository is formatted by clang-format-14
# with .clang-format; prints the files that are not and exits 1. --fix formats
# them in place instead.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --packages-only clang-format-14
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format-14 -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format-14 --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "fpx format: ${#bad[@]} files differ from clang-format-14 (scripts/check-format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "fpx format: ${#files[@]} files formatted"
