#!/usr/bin/env bash
# Fails, listing the files and the first lines of the change, when clang-format (.clang-format at
# the top of the tree) would change any C++ source or header of the project. The files are checked
# on every core at once; only those that differ are diffed.
set -euo pipefail
source="$1"
format="${2:-clang-format}"
cd "$source"
mapfile -t files < <(find core app widgets python tests \( -name '*.cpp' -o -name '*.h' \) -not -path 'tests/data/*' | sort)
[ ${#files[@]} -gt 100 ] || { echo "only ${#files[@]} sources found under $source"; exit 1; }
listing=$(mktemp)
trap 'rm -f "$listing"' EXIT
# A file clang-format cannot read or format is listed as differing too (cmp fails on its empty output).
printf '%s\0' "${files[@]}" |
  xargs -0 -n 8 -P "$(nproc)" bash -c 'for f; do "$0" --style=file "$f" 2>/dev/null | cmp -s - "$f" || echo "$f"; done' "$format" \
    >"$listing"
if [ -s "$listing" ]; then
  while read -r f; do
    echo "not formatted: $f (clang-format -i $f)"
    diff -u "$f" <("$format" --style=file "$f") | head -20 || true
  done < <(sort "$listing")
  exit 1
fi
echo "${#files[@]} files formatted"
