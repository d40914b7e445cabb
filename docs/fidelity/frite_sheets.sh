#!/usr/bin/env bash
# Before/after contact sheets of the nine Frite documents in
# ../shared/data/frite, each run with the defaults by two builds: BEFORE
# (say, a build of the commit before a change) and AFTER (this one).
# Written next to this script as frite_NAME_before.png and
# frite_NAME_after.png (onion-skin sheets: keys grey, frames black). Needs
# GL builds and ../shared/data.
#   docs/fidelity/frite_sheets.sh BEFORE_BUILD_DIR [AFTER_BUILD_DIR] [FRITE_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
before="$1"
after="${2:-$root/build}"
frite="${3:-$root/../shared/data/frite}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
docs=(hand/keys.xml hand/animated.xml spiral/spiral.xml growing-roots/growing_roots.xml cacarosa/animated.xml
      floursack/animated.xml study/Lukas/animated.xml richards-williams-front-walk/animated.xml
      munchzoom/animated.xml)
for doc in "${docs[@]}"; do
  name=$(echo "$doc" | sed 's|/animated.xml||; s|\.xml$||; s|[/.]|_|g; s|richards-williams-front-walk|walk|')
  for side in before after; do
    build=$before
    [ "$side" = after ] && build=$after
    "$build/inbetween" "$frite/$doc" --format svg --sheet --name "$name" -o "$tmp/$name-$side" -q
    cp "$tmp/$name-$side/${name}_sheet.png" "$here/frite_${name}_$side.png"
  done
done
ls -l "$here"/frite_*.png
