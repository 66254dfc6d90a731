#!/bin/sh
# The help text help2man turns into the man page (packaging/CMakeLists.txt):
# `--version` as platefit answers it; `--help` the top-level help, then a
# section per subcommand of its table ("*platefit NAME*", help2man's mark of a
# section) holding that subcommand's own --help, so the page has every
# subcommand and option. PLATEFIT names the program.
# The usage lines that open each help (up to its first blank line) are kept
# apart, one paragraph each, so that help2man does not run them together.
set -eu
if [ "${1:-}" = --version ]; then
  exec "$PLATEFIT" --version
fi
usage_apart() {
  sed '1,/^$/ { /^$/!G }'
}
"$PLATEFIT" --help | usage_apart
"$PLATEFIT" --help | sed -n '/^subcommands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p' | while read -r name; do
  printf '\n*platefit %s*\n' "$name"
  "$PLATEFIT" "$name" --help | usage_apart
done
