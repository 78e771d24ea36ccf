#!/usr/bin/env bash
# `cmake --install` into a fresh prefix: the programs, the menu entry (valid, opening .ovu files in the app),
# its icon, and the MIME type of .ovu that the entry names.
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
fail() { echo "test_install: $*" >&2; exit 1; }
for f in bin/overunder bin/overunder-cli share/applications/io.github.overunder.Overunder.desktop \
    share/icons/hicolor/scalable/apps/overunder.svg share/mime/packages/overunder.xml; do
    [[ -s $prefix/$f ]] || fail "$f is not installed"
done
entry=$prefix/share/applications/io.github.overunder.Overunder.desktop
grep -qx 'Exec=overunder %f' "$entry" || fail "the menu entry does not open a file in the app"
grep -qx 'Icon=overunder' "$entry" || fail "the menu entry's icon is not the installed one"
grep -qx 'MimeType=application/x-overunder-scene;' "$entry" || fail "the menu entry does not take .ovu files"
grep -q '<mime-type type="application/x-overunder-scene">' "$prefix/share/mime/packages/overunder.xml" ||
    fail "the MIME type the entry names is not defined"
grep -q '<glob pattern="\*.ovu"/>' "$prefix/share/mime/packages/overunder.xml" || fail "the MIME type does not match .ovu"
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$entry" || fail "desktop-file-validate refuses the menu entry"
fi
if command -v xmllint >/dev/null; then
    xmllint --noout "$prefix/share/mime/packages/overunder.xml" "$prefix/share/icons/hicolor/scalable/apps/overunder.svg" ||
        fail "the MIME file or the icon is not well-formed XML"
fi
# The installed CLI runs.
"$prefix/bin/overunder-cli" --help >/dev/null || fail "the installed overunder-cli does not run"
echo "test_install: installed and valid under $prefix"
