#!/usr/bin/env bash
# The installed desktop entry is valid and offers platefit for every file type
# it opens; the MIME package parses, and the shared MIME database built from it
# tells a plan from other JSON by its "format" key, whatever the file's name.
source "$(dirname "$0")/common.sh"
command -v desktop-file-validate > /dev/null ||
  skip "desktop-file-validate is missing (Debian package desktop-file-utils)"

install_into "$work/prefix"
entry=$work/prefix/share/applications/platefit.desktop
mime=$work/prefix/share/mime/packages/platefit.xml
desktop-file-validate "$entry" || fail "desktop-file-validate refused $entry"
must_contain "$entry" "Exec=platefit %f" "the desktop entry"
sed -n 's/^MimeType=//p' "$entry" | tr ';' '\n' > "$work/types.txt"
for type in model/stl model/obj image/x-nrrd image/x-nifti image/x-metaimage application/x-platefit-plan+json; do
  grep -qxF "$type" "$work/types.txt" || fail "the desktop entry's MimeType lacks $type"
done
if command -v xmllint > /dev/null; then
  xmllint --noout "$mime" || fail "xmllint refused $mime"
else
  python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$mime" ||
    fail "$mime is not well-formed XML"
fi
# Every type the entry names is defined: by platefit.xml or the shared database.
while read -r type; do
  [ -n "$type" ] || continue # after the list's closing ';'
  grep -qF "type=\"$type\"" "$mime" || [ -e "/usr/share/mime/$type.xml" ] ||
    fail "the desktop entry names $type, which no MIME package defines"
done < "$work/types.txt"

command -v update-mime-database > /dev/null && command -v gio > /dev/null ||
  skip "the entry validates; update-mime-database or gio is missing, so the MIME types were not tried"
XDG_DATA_HOME=$work/prefix/share update-mime-database "$work/prefix/share/mime" || fail "update-mime-database refused $mime"
cd "$work"
printf '{\n  "format": "platefit-plan",\n  "fractures": [],\n  "version": 3\n}\n' > surgery.json
printf '{"format":"platefit-plan","version":3}' > compact.json
printf '{\n  "format": "something else"\n}\n' > other.json
printf 'NRRD0004\ntype: short\n' > head.nrrd
content_type() {
  XDG_DATA_HOME=$work/prefix/share XDG_DATA_DIRS=/usr/share gio info -a standard::content-type "$1" 2> /dev/null |
    sed -n 's/^ *standard::content-type: //p'
}
for case in surgery.json=application/x-platefit-plan+json compact.json=application/x-platefit-plan+json \
            other.json=application/json head.nrrd=image/x-nrrd; do
  file=${case%%=*}
  expected=${case#*=}
  found=$(content_type "$file")
  [ "$found" = "$expected" ] || fail "$file is taken as '$found', not $expected"
done
echo "desktop entry valid; plans told from JSON by their format key; NRRD by its name"
