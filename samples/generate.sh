#!/usr/bin/env bash
# Regenerates the sample key drawings with the project's deterministic
# generator (cmd/roughgen). Same build, same files: run it after changing
# roughgen and commit the result. Usage: samples/generate.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
gen=${1:-$here/../build}/roughgen

# 01: one shape, one style (long overlapping strokes), two drawings of it (paper Fig. 6).
blob="shape=blob,shape_seed=7,cx=400,cy=300,r=180"
$gen "$here/01_style/key1.json" --layer "name=blob,$blob,len=100,coverage=2.6,offset=3,thickness=2.5,seed=11"
$gen "$here/01_style/key2.json" --layer "name=blob,$blob,len=100,coverage=2.6,offset=3,thickness=2.5,seed=21"

# 02: one shape, a change of style: long strokes to short hatchy ones (Fig. 7).
$gen "$here/02_style_change/key1.json" --layer "name=blob,$blob,len=100,coverage=2.2,offset=3,thickness=2.5,seed=11"
$gen "$here/02_style_change/key2.json" --layer "name=blob,$blob,len=45,len_jitter=0.5,coverage=3,offset=5,tilt=8,thickness=2.5,seed=12"

# 03: thickness varying between keys: thick at the bottom to thick at the top (Fig. 8).
wave="shape=circle,cx=400,cy=300,r=160"
$gen "$here/03_thickness/key1.json" --layer "name=circle,$wave,len=90,coverage=2.5,offset=3,thickness=3,thickness_grad=2.5,seed=31"
$gen "$here/03_thickness/key2.json" --layer "name=circle,$wave,len=90,coverage=2.5,offset=3,thickness=3,thickness_grad=-2.5,seed=32"

# 04: a moving, deforming shape registered by a lattice: key 2 is key 1's shape
# turned by 50 degrees, scaled by 1.15 about its centre and moved, drawn anew.
wave4="shape=wave,r=170,bend=60"
$gen "$here/04_moving/key1.json" --canvas 1000x700 \
  --layer "name=wave,$wave4,cx=330,cy=380,rot=0,len=50,coverage=3.5,offset=3,thickness=2.5,seed=41" \
  --lattice "$here/04_moving/lattice.json" --move "rot=50,scale=1.15,dx=300,dy=-80,px=330,py=380"
$gen "$here/04_moving/key2.json" --canvas 1000x700 \
  --layer "name=wave,shape=wave,r=195.5,bend=69,cx=630,cy=300,rot=50,len=50,coverage=3.5,offset=3,thickness=2.5,seed=42"
