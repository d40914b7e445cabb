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

# 05: three keys, two layers moving differently: a body drawn three times in
# place, and an arm turning 40 degrees per interval about the shoulder, each
# interval registered by its own lattice (paper Figs. 1, 13). Layered scene.
d=$here/05_multi_layer
body="name=body,shape=blob,shape_seed=3,cx=380,cy=330,r=120,len=60,coverage=3,offset=3,thickness=2.5"
arm="name=arm,shape=line,r=150,bend=25,len=35,coverage=4,offset=2.5,thickness=2"
for k in 0 1 2; do
  $gen "$d/body_key$k.json" --layer "$body,seed=5$k"
done
$gen "$d/arm_key0.json" --layer "$arm,cx=610,cy=330,rot=0,seed=60" --lattice "$d/arm_interval0.lattice.json" \
  --move "rot=40,px=500,py=330"
$gen "$d/arm_key1.json" --layer "$arm,cx=584.265,cy=400.707,rot=40,seed=61" --lattice "$d/arm_interval1.lattice.json" \
  --move "rot=40,px=500,py=330"
$gen "$d/arm_key2.json" --layer "$arm,cx=519.101,cy=438.329,rot=80,seed=62"

# 06: the paper's Table 2 workload: two keys of 70 and 48 rough strokes (one
# layer, several shapes), a lattice turning the drawing by 12 degrees, 46
# inbetweens; N = 20 and the density filter give about 1,170 candidates.
d=$here/06_table2
a="name=figure,shape=blob,shape_seed=11,cx=420,cy=300,r=170"
b="name=figure,shape=wave,cx=420,cy=520,r=200,bend=30"
$gen "$d/key1.json" --canvas 900x700 --layer "$a,len=80,count=48,offset=3,seed=71" --layer "$b,len=70,count=22,offset=3,seed=72" \
  --lattice "$d/lattice.json" --move "rot=12,px=420,py=380,dx=20"
$gen "$d/key2.json" --canvas 900x700 \
  --layer "name=figure,shape=blob,shape_seed=11,cx=456.633,cy=301.748,r=170,rot=12,len=115,count=33,offset=4,seed=73" \
  --layer "name=figure,shape=wave,cx=410.892,cy=516.941,r=200,bend=30,rot=12,len=100,count=15,offset=4,seed=74"

# 07: the large Table 2 variant: 215 and 218 strokes (about 5,600 candidates).
d=$here/07_table2_large
$gen "$d/key1.json" --canvas 1200x900 \
  --layer "name=figure,shape=blob,shape_seed=21,cx=600,cy=420,r=300,len=70,count=120,offset=4,seed=81" \
  --layer "name=figure,shape=blob,shape_seed=22,cx=600,cy=420,r=140,len=60,count=60,offset=3,seed=82" \
  --layer "name=figure,shape=wave,cx=600,cy=800,r=380,bend=40,len=80,count=35,offset=3,seed=83" \
  --lattice "$d/lattice.json" --move "rot=-8,px=600,py=500"
$gen "$d/key2.json" --canvas 1200x900 \
  --layer "name=figure,shape=blob,shape_seed=21,cx=588.866,cy=420.779,r=300,rot=-8,len=70,count=122,offset=4,seed=91" \
  --layer "name=figure,shape=blob,shape_seed=22,cx=588.866,cy=420.779,r=140,rot=-8,len=60,count=60,offset=3,seed=92" \
  --layer "name=figure,shape=wave,cx=641.752,cy=797.08,r=380,bend=40,rot=-8,len=80,count=36,offset=3,seed=93"
