# What the install tests share (sourced): a temporary folder removed on exit,
# skipping, failing with a message, and installing the build into a prefix.
# ctest gives them (tests/install/CMakeLists.txt): PLATEFIT_BUILD_DIR,
# PLATEFIT_SOURCE_DIR, PLATEFIT_VERSION (the project's), PLATEFIT_PROGRAM (the
# built program), PLATEFIT_HAS_SAMPLE and PLATEFIT_HAS_MAN_PAGE (1 or 0).
set -euo pipefail

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# ctest counts exit code 77 as skipped (SKIP_RETURN_CODE, tests/install/CMakeLists.txt).
skip() {
  echo "skipped: $*"
  exit 77
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# install_into PREFIX: cmake --install of the build tree, as a user would.
install_into() {
  cmake --install "$PLATEFIT_BUILD_DIR" --prefix "$1" > "$work/install.log" || {
    cat "$work/install.log" >&2
    fail "cmake --install $PLATEFIT_BUILD_DIR --prefix $1 failed"
  }
}

# must_contain FILE TEXT WHAT: FILE holds TEXT (fixed string), or the test fails naming WHAT.
must_contain() {
  grep -qF -- "$2" "$1" || fail "$3: '$2' is not in $1"
}
