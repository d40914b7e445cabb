#!/usr/bin/env bash
# Before/after contact sheets of real Frite documents and of a synthetic
# tight circle, under three rules: the paper's literal method (--paper), the
# paper's candidates with the length budget (--ink-offset off --budget
# balanced: the tool before the ink filter and the ink budget) and the
# defaults; onion-skin sheets (keys grey,
# frames black) and one middle inbetween at full size, written next to this
# script as NAME_RULES.png and NAME_frameF_RULES.png. Needs a GL build and
# ../shared/data.
#   docs/fidelity/sheets.sh [BUILD_DIR] [FRITE_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
bin="$build/inbetween"
frite="${2:-$root/../shared/data/frite}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
render() {  # name frames one-frame inputs...
  local name="$1" frames="$2" frame="$3"
  shift 3
  for rules in paper loose default; do
    flags=()
    [ "$rules" = paper ] && flags=(--paper)
    [ "$rules" = loose ] && flags=(--ink-offset off --budget balanced)
    "$bin" "$@" "${flags[@]}" --frames "$frames" --format svg --sheet --name "$name" -o "$tmp/$name-$rules" -q
    cp "$tmp/$name-$rules/${name}_sheet.png" "$here/${name}_$rules.png"
    # One inbetween at full size, where the sheet is too small to judge.
    "$bin" "$@" "${flags[@]}" --frames "$frame" --format png --name "$name" -o "$tmp/$name-$rules-frame" -q
    cp "$tmp/$name-$rules-frame/${name}_$(printf %04d "$frame").png" "$here/${name}_frame${frame}_$rules.png"
  done
}
render walk 0-12 4 "$frite/richards-williams-front-walk/animated.xml"
render floursack 0-16 12 "$frite/floursack/animated.xml"
render cacarosa 0-31 16 "$frite/cacarosa/animated.xml"
render munchzoom 0-19 14 "$frite/munchzoom/animated.xml"
# Two rough drawings of one tight circle (strokes about 1 px off the curve).
for s in 1 2; do
  "$build/roughgen" "$tmp/circle$s.json" --canvas 512x512 \
    --layer "shape=circle,cx=256,cy=256,r=150,len=90,offset=1,wobble=0.5,tilt=1,seed=$((s + 60))"
done
render circle 0-10 5 "$tmp/circle1.json" "$tmp/circle2.json" -n 9
ls -l "$here"/*.png
