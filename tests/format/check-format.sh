#!/usr/bin/env bash
# Fails, listing the files and the first lines of the change, when clang-format (.clang-format at
# the top of the tree) would change any C++ source or header of the project.
set -euo pipefail
source="$1"
format="${2:-clang-format}"
cd "$source"
mapfile -t files < <(find core app widgets python tests \( -name '*.cpp' -o -name '*.h' \) -not -path 'tests/data/*' | sort)
[ ${#files[@]} -gt 100 ] || { echo "only ${#files[@]} sources found under $source"; exit 1; }
bad=0
for f in "${files[@]}"; do
  if ! diff -u "$f" <("$format" --style=file "$f") >/tmp/format-diff.$$ 2>&1; then
    echo "not formatted: $f (clang-format -i $f)"
    head -20 /tmp/format-diff.$$
    bad=1
  fi
done
rm -f /tmp/format-diff.$$
[ $bad -eq 0 ] && echo "${#files[@]} files formatted"
exit $bad
