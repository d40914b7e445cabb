#!/usr/bin/env bash
# Before/after contact sheets of real Frite documents: the paper's literal
# rules (--paper) and the defaults, as onion-skin sheets (keys grey, frames
# black), written next to this script. Needs a GL build and ../shared/data.
#   docs/fidelity/sheets.sh [BUILD_DIR] [FRITE_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${1:-$root/build}/inbetween"
frite="${2:-$root/../shared/data/frite}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
render() {  # name document frames one-frame
  for rules in paper default; do
    flags=()
    [ "$rules" = paper ] && flags=(--paper)
    "$bin" "$frite/$2" "${flags[@]}" --frames "$3" --format svg --sheet --name "$1" -o "$tmp/$1-$rules" -q
    cp "$tmp/$1-$rules/$1_sheet.png" "$here/$1_$rules.png"
    # One inbetween at full size, where the sheet is too small to judge.
    "$bin" "$frite/$2" "${flags[@]}" --frames "$4" --format png --name "$1" -o "$tmp/$1-$rules-frame" -q
    cp "$tmp/$1-$rules-frame/$1_$(printf %04d "$4").png" "$here/$1_frame$4_$rules.png"
  done
}
render walk richards-williams-front-walk/animated.xml 0-12 2
render floursack floursack/animated.xml 0-16 12
render munchzoom munchzoom/animated.xml 0-19 14
ls -l "$here"/*.png
