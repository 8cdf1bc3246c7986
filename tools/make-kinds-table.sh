#!/bin/sh
# make-kinds-table.sh [ANCF] - prints the "Kinds" table of
# docs/case-format.md from the engine's registries (`ancf kinds`), to paste
# there when a kind is added; tests/check_docs_kinds.py checks the table.
ANCF=${1:-build/ancf}
echo "| category | names |"
echo "| --- | --- |"
"$ANCF" kinds | while IFS=: read -r cat names; do
  printf '| `%s` |' "$cat"
  echo "$names" | tr ',' '\n' | sed 's/^ *//; s/^\(.*\)$/ `\1`/' | paste -sd, -
  echo " |"
done | sed 'N;s/\n//'
