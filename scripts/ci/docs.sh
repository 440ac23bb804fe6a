#!/usr/bin/env bash
# Docs check: every relative Markdown link `[text](path)` in a tracked .md file names a file or
# folder of the tree (the part before '#'), and so does every page `docs/....md` the text names
# outside a link (placeholders in capitals, like docs/results/NAME.md, are not files and are
# left out). Web links and anchors inside a page are not checked. A few seconds, no build.
# Usage: bash scripts/ci/docs.sh
set -uo pipefail
cd "$(dirname "$0")/../.."
status=0
while IFS= read -r -d '' md; do
  dir=$(dirname "$md")
  while IFS=: read -r line link; do
    target=${link%%#*}
    [ -z "$target" ] && continue
    case $target in http:* | https:* | mailto:*) continue ;; esac
    if [ ! -e "$dir/$target" ]; then
      echo "$md:$line: link to a missing file: $link"
      status=1
    fi
  done < <(grep -noE '\]\([^) ]+\)' "$md" | sed -E 's/^([0-9]+):\]\((.*)\)$/\1:\2/')
  while IFS=: read -r line path; do
    [[ "$path" =~ [A-Z]{3,} ]] && continue
    if [ ! -e "$path" ]; then
      echo "$md:$line: names a missing page: $path"
      status=1
    fi
  done < <(grep -noE '(^|[^A-Za-z0-9_./(-])docs/[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md' "$md" |
    sed -E 's/^([0-9]+):[^d]?/\1:/')
done < <(git ls-files -z '*.md')
[ $status -eq 0 ] && echo "docs check: ok ($(git ls-files '*.md' | wc -l) pages)"
exit $status
