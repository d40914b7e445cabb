#!/usr/bin/env bash
# `cmake --install BUILD --prefix P` gives a working P/bin/inbetween: it runs
# a sample, finds its OpenImageIO module in P/lib/inbetween (relative to the
# executable, not the build folder) for PNG output, and P/share/man/man1
# holds its man page.   tests/cli/install_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$(realpath "$1")
src=$(realpath "$2")
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
failed=0
fail() { echo "FAILED: $*" >&2; failed=1; }
cmake --install "$build" --prefix "$prefix" >/dev/null || { echo "FAILED: cmake --install"; exit 1; }
[ -x "$prefix/bin/inbetween" ] || fail "no bin/inbetween"
[ -f "$prefix/share/man/man1/inbetween.1" ] || fail "no man page"
"$prefix/bin/inbetween" --version | grep -q "^inbetween " || fail "--version"
k="$src/samples/01_style"
unset INBETWEEN_MODULE_DIR
LD_DEBUG=files "$prefix/bin/inbetween" "$k/key1.json" "$k/key2.json" -n 2 --format svg,png -q -o "$prefix/out" \
  2>"$prefix/ld.log" || fail "the installed copy did not run a sample: $(grep -v '^ *[0-9]*:' "$prefix/ld.log" | tail -2)"
[ "$(ls "$prefix/out" | grep -c '\.png$')" -eq 4 ] || fail "no PNG frames from the installed copy"
grep -q "file=$prefix/lib/inbetween/inbetween_oiio.so" "$prefix/ld.log" ||
  fail "the installed copy did not open its own module ($(grep -o 'file=[^ ]*oiio[^ ]*' "$prefix/ld.log" | head -1))"
[ "$failed" -eq 0 ] && echo "install_test: the installed copy runs a sample and finds its module"
exit "$failed"
