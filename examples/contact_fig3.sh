#!/bin/sh
# Paper Fig. 3 with `softgrasp contact`: max torsional friction against normal force at the pad's
# three locations, plus a Hertz check of the hemisphere. Writes into ./contact_fig3/ (docs/cli.md).
# Usage: examples/contact_fig3.sh [path/to/softgrasp]   (about a minute on 2 cores)
set -eu
softgrasp=${1:-softgrasp}
mkdir -p contact_fig3

# hemisphere vs Hertz (R = 10 mm, E = 1 MPa, a/R = 0.07): contact_radius vs hertz.contact_radius
"$softgrasp" contact --finger sphere --radius 0.01 --youngs 1e6 --mu 0.5 --force 0.05 \
  --json > contact_fig3/sphere.json

# the pad (E = 0.8 MPa, mu = 1): one sweep per location, each with its plot and table
for location in flat intermediate round; do
  "$softgrasp" contact --finger pad --location "$location" --forces 0.25:2:8 --resolution 0.001 \
    --plot "contact_fig3/pad_$location.svg" --csv "contact_fig3/pad_$location.csv" \
    --mujoco-force 1 --json > "contact_fig3/pad_$location.json"
done
echo "wrote contact_fig3/: sphere.json, pad_{flat,intermediate,round}.{json,csv,svg}"
