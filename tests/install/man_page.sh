#!/usr/bin/env bash
# The man page keeps in step with the program: it has a section for every
# subcommand `platefit --help` lists (the CLI's table, and those main adds), and
# each section names every option of that subcommand's --help.
source "$(dirname "$0")/common.sh"
[ "$PLATEFIT_HAS_MAN_PAGE" = 1 ] || skip "no man page was built (help2man is missing)"
page=$PLATEFIT_BUILD_DIR/man/platefit.1
[ ! "$page" -ot "$PLATEFIT_PROGRAM" ] || fail "$page is older than $PLATEFIT_PROGRAM: build the target platefit_man"
# The page as text: roff's escaped hyphens and font changes undone.
sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' "$page" > "$work/page.txt"

"$PLATEFIT_PROGRAM" --help > "$work/help.txt"
must_contain "$work/page.txt" "--version" "the man page"
mapfile -t names < <(sed -n '/^subcommands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p' "$work/help.txt")
[ "${#names[@]}" -ge 8 ] || fail "platefit --help lists ${#names[@]} subcommands; expected at least 8"
for name in "${names[@]}"; do
  heading=".SH \"PLATEFIT ${name^^}\""
  grep -qxF -- "$heading" "$work/page.txt" || fail "the man page has no section for 'platefit $name'"
  # The section: from its heading to the next one.
  awk -v heading="$heading" '$0 == heading { inside = 1; next } /^\.SH/ { inside = 0 } inside' \
    "$work/page.txt" > "$work/section.txt"
  "$PLATEFIT_PROGRAM" "$name" --help > "$work/usage.txt"
  for option in $(grep -oE -- '--[a-z][a-z0-9-]*' "$work/usage.txt" | sort -u); do
    must_contain "$work/section.txt" "$option" "the man page's section on platefit $name"
  done
done
echo "the man page has all ${#names[@]} subcommands (${names[*]}) and every option of each"
