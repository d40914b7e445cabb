#!/usr/bin/env bash
# The Debian package (CI, as root): built by CPack in BUILD, installed with
# dpkg (its declared dependencies must already be there: setup.sh installs
# them), `inbetween --version` and a sample run from /usr/bin with a PNG
# through /usr/lib/inbetween's module, then removed again.
#   tests/cli/deb_test.sh BUILD_DIR
set -euo pipefail
build=$(realpath "$1")
src=$(cd "$(dirname "$0")/../.." && pwd)
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/inbetween_*.deb | head -1)
dpkg-deb -f "$deb" Depends | grep -q libopenimageio || { echo "deb_test: no OpenImageIO dependency declared"; exit 1; }
if dpkg-query -W -f='${Status}' inbetween 2>/dev/null | grep -q "install ok installed"; then
  echo "deb_test: inbetween is already installed here; not touching it"; exit 1
fi
dpkg -i "$deb" >/dev/null
trap 'dpkg --purge inbetween >/dev/null' EXIT
out=$(mktemp -d)
/usr/bin/inbetween --version
/usr/bin/inbetween "$src/samples/01_style/key1.json" "$src/samples/01_style/key2.json" -n 2 --format svg,png -q -o "$out"
test "$(ls "$out" | grep -c '\.png$')" -eq 4
man -w inbetween >/dev/null 2>&1 || test -f /usr/share/man/man1/inbetween.1
rm -rf "$out"
echo "deb_test: $(basename "$deb") installed, ran a sample, removed"
