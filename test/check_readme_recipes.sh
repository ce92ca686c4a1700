#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The documentation's recipes are the commands the tests run, word for word: the ```sh block that follows the line
# "<!-- recipe NAME: FILE -->" in README.md or a page doc/*.md holds the lines of FILE between "# recipe NAME: begin"
# and "# recipe NAME: end" (indentation aside), for each NAME given; each marker is in exactly one place.
# Usage: check_readme_recipes.sh <source dir> NAME...
set -euo pipefail
root=$1
shift
fail() {
  echo "FAIL: $*"
  exit 1
}
# The lines of a recipe without their leading blanks, one per line.
readme_recipe() { # <name> <document>
  awk -v name="$1" '
    index($0, "<!-- recipe " name ": ") == 1 { found = 1; next }
    found == 1 && /^```sh$/ { found = 2; next }
    found == 2 && /^```$/ { exit }
    found == 2 { sub(/^[ \t]+/, ""); print }
    found == 1 { exit }' "$2"
}
file_recipe() { # <name> <file>
  awk -v name="$1" '
    { line = $0; sub(/^[ \t]+/, "", line) }
    index(line, "# recipe " name ": begin") == 1 { inside = 1; next }
    index(line, "# recipe " name ": end") == 1 { exit }
    inside { print line }' "$2"
}
documents=("$root/README.md" "$root"/doc/*.md)
for name in "$@"; do
  doc=""
  markers=0
  for d in "${documents[@]}"; do
    n=$(grep -c "^<!-- recipe $name: .* -->$" "$d") || true
    if [ "$n" -gt 0 ]; then
      markers=$((markers + n))
      doc=$d
    fi
  done
  [ "$markers" -eq 1 ] || fail "README.md and doc/*.md have $markers lines '<!-- recipe $name: FILE -->', expected 1"
  where=${doc#"$root/"}
  file=$(sed -n "s/^<!-- recipe $name: \(.*\) -->$/\1/p" "$doc")
  [ -f "$root/$file" ] || fail "the recipe $name of $where names $file, which does not exist"
  readme=$(readme_recipe "$name" "$doc")
  [ -n "$readme" ] || fail "$where has no \`\`\`sh block after '<!-- recipe $name: $file -->'"
  used=$(file_recipe "$name" "$root/$file")
  [ -n "$used" ] || fail "$file has no lines between '# recipe $name: begin' and '# recipe $name: end'"
  if [ "$readme" != "$used" ]; then
    echo "FAIL: the recipe $name of $where is not what $file runs:"
    diff <(printf '%s\n' "$readme") <(printf '%s\n' "$used") |
      sed 's/^</'"${where//\//\\/}"':/; s/^>/'"${file//\//\\/}"':/'
    exit 1
  fi
  echo "recipe $name: $where and $file agree ($(printf '%s\n' "$readme" | wc -l) lines)"
done
