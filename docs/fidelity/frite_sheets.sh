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
docs=(hand_keys:hand/keys.xml hand:hand/animated.xml spiral:spiral/spiral.xml
      growing_roots:growing-roots/growing_roots.xml cacarosa:cacarosa/animated.xml floursack:floursack/animated.xml
      lukas:study/Lukas/animated.xml walk:richards-williams-front-walk/animated.xml munchzoom:munchzoom/animated.xml)
for entry in "${docs[@]}"; do
  name=${entry%%:*}
  doc=${entry#*:}
  for side in before after; do
    build=$before
    [ "$side" = after ] && build=$after
    "$build/inbetween" "$frite/$doc" --format svg --sheet --name "$name" -o "$tmp/$name-$side" -q
    cp "$tmp/$name-$side/${name}_sheet.png" "$here/frite_${name}_$side.png"
  done
done
ls -l "$here"/frite_*.png
