#!/usr/bin/env bash
# cmake --install puts every file in place, and the installed program runs from
# anywhere with no file of the source or build tree: the prefix is moved after
# installing, and the program is run from another folder with a bare
# environment and the source and build trees hidden (an empty tmpfs over each,
# in a mount namespace of its own). Where the system allows no such namespace,
# the program is checked to name no path into either tree instead.
source "$(dirname "$0")/common.sh"
[ "$PLATEFIT_HAS_SAMPLE" = 1 ] || skip "no sample skull to place a plate on (Debian package libcgal-demo)"

install_into "$work/staged"
mv "$work/staged" "$work/moved"
prefix=$work/moved
files=(bin/platefit share/applications/platefit.desktop share/mime/packages/platefit.xml
       share/icons/hicolor/scalable/apps/platefit.svg share/platefit/skull_2.9.inr)
if [ "$PLATEFIT_HAS_MAN_PAGE" = 1 ]; then
  files+=(share/man/man1/platefit.1)
else
  echo "no man page to check (help2man is missing)"
fi
for file in "${files[@]}"; do
  [ -s "$prefix/$file" ] || fail "cmake --install did not install $file"
done
trees=("$(realpath "$PLATEFIT_SOURCE_DIR")" "$(realpath "$PLATEFIT_BUILD_DIR")")

# hidden COMMAND...: runs COMMAND with both trees covered by an empty tmpfs.
hidden() {
  unshare --mount --map-root-user sh -c '
    for tree in "$1" "$2"; do
      if [ -d "$tree" ]; then mount -t tmpfs hidden "$tree"; fi
    done
    shift 2
    exec "$@"' sh "${trees[@]}" "$@"
}
if hidden true 2> /dev/null; then
  hidden test -e "${trees[1]}/CMakeCache.txt" && fail "the build tree is still seen with it hidden"
  echo "the source and build trees are hidden from the installed program"
else
  echo "no mount namespace here: checking that the program names no path into the trees instead"
  hidden() { "$@"; }
  objcopy --strip-debug "$prefix/bin/platefit" "$work/platefit-without-debug-info"
  for tree in "${trees[@]}"; do
    if grep -qF -- "$tree" "$work/platefit-without-debug-info"; then
      fail "the installed program names a path into $tree"
    fi
  done
fi

mkdir "$work/elsewhere" "$work/home"
cp "$prefix/share/platefit/skull_2.9.inr" "$work/elsewhere/skull.inr"
cd "$work/elsewhere"
run() {
  hidden env -i PATH=/usr/bin:/bin HOME="$work/home" "$prefix/bin/platefit" "$@"
}

run --version > version.txt || fail "platefit --version exited with $?"
grep -qE "^platefit $PLATEFIT_VERSION( \(git [0-9a-f]+(-dirty)?\))?$" version.txt ||
  fail "platefit --version printed '$(cat version.txt)', not platefit $PLATEFIT_VERSION"
run plates > plates.txt || fail "platefit plates exited with $?"
must_contain plates.txt M-4138 "platefit plates"
run place --mesh skull.inr --iso 2.9 --plate M-4138 --center 120,40,130 --out plate.stl \
    --save-plan skull_plan.json > place.txt 2>&1 || { cat place.txt; fail "platefit place exited with $?"; }
[ "$(stat -c %s plate.stl)" -gt 84 ] || fail "platefit place wrote no triangles to plate.stl"
must_contain skull_plan.json '"format": "platefit-plan"' "the saved plan"
run export --plan skull_plan.json --out plates.stl > export.txt 2>&1 ||
  { cat export.txt; fail "platefit export exited with $?"; }
cmp -s plate.stl plates.stl || fail "export of the saved plan wrote another plate than place did"
echo "installed into a prefix, moved, and run from $PWD: $(cat version.txt), plates, place, export"
