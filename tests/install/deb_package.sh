#!/usr/bin/env bash
# `cpack -G DEB` makes platefit_<version>_<arch>.deb: its Depends name the
# runtime libraries the program links (never a -dev package), it holds what
# cmake --install puts in place, and the program unpacked from it into a
# throwaway root runs there.
source "$(dirname "$0")/common.sh"
for tool in cpack dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" > /dev/null || skip "$tool is missing (Debian packages cmake, dpkg-dev)"
done

cpack -G DEB --config "$PLATEFIT_BUILD_DIR/CPackConfig.cmake" -B "$work/out" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack -G DEB failed"; }
deb=$work/out/platefit_${PLATEFIT_VERSION}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || fail "cpack wrote no $(basename "$deb"): $(ls "$work/out")"

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# The package names alone, one a line (alternatives and versions dropped).
tr ',|' '\n\n' <<< "$depends" | sed -e 's/^ *//' -e 's/ .*//' > "$work/depends.txt"
if grep -qE -- '-dev$' "$work/depends.txt"; then
  fail "the package depends on a -dev package: $depends"
fi
for library in libc6 libstdc++6 libembree3-3 libglfw3 zlib1g libgdcm3.0 libegl1 libmeshoptimizer2d; do
  grep -qxF "$library" "$work/depends.txt" || fail "Depends lacks $library: $depends"
done

dpkg-deb -c "$deb" | awk '{ print $6 }' > "$work/contents.txt"
for file in ./usr/bin/platefit ./usr/share/applications/platefit.desktop ./usr/share/mime/packages/platefit.xml \
            ./usr/share/icons/hicolor/scalable/apps/platefit.svg ./usr/share/platefit/skull_2.9.inr; do
  grep -qxF "$file" "$work/contents.txt" || fail "the package does not hold $file"
done
if [ "$PLATEFIT_HAS_MAN_PAGE" = 1 ]; then
  grep -qxF ./usr/share/man/man1/platefit.1 "$work/contents.txt" || fail "the package does not hold the man page"
fi

dpkg-deb -x "$deb" "$work/root"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
env -i PATH=/usr/bin:/bin "$work/root/usr/bin/platefit" --version | grep -qE "^platefit $PLATEFIT_VERSION" ||
  fail "the packaged program does not print its version"
env -i PATH=/usr/bin:/bin "$work/root/usr/bin/platefit" plates | grep -qF M-4322 ||
  fail "the packaged program does not list the catalog"
echo "$(basename "$deb"): $(wc -l < "$work/contents.txt") entries; unpacked, it runs"
