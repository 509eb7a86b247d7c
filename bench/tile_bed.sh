#!/usr/bin/env bash
# Tiles a settled bed (LAMMPS data file, atom_style sphere, periodic in x and y) nx x ny times in
# the plane: the copies are exact continuations of each other across the periodic faces.
# usage: bench/tile_bed.sh BED NX NY > TILED.data
# bench/tile_bed.sh bench/beds/bed10k_mu0.5.data 5 2 makes the 100k bed of bench/beds/README.md.
set -euo pipefail
bed=$1 nx=$2 ny=$3
awk -v nx="$nx" -v ny="$ny" '
  function g(v) { return sprintf("%.9g", v) }
  /^settled bed/ { sub(/replicated [0-9]+ x [0-9]+/, "replicated " nx " x " ny); print; next }
  / atoms$/ { n = $1; print n * nx * ny " atoms"; next }
  / xlo xhi$/ { lx = $2 - $1; print $1 " " g($1 + nx * lx) " xlo xhi"; next }
  / ylo yhi$/ { ly = $2 - $1; print $1 " " g($1 + ny * ly) " ylo yhi"; next }
  /^Atoms/ { print; atoms = 1; next }
  atoms && NF == 7 { line[++k] = $0; next }
  { if (!atoms) print; else blank = blank $0 "\n" }
  END {
    printf "%s", blank
    for (c = 0; c < nx * ny; ++c) {
      ix = int(c / ny); iy = c % ny  # y fastest, as the shipped beds were made
      for (i = 1; i <= k; ++i) {
        split(line[i], f, " ")
        print f[1] + c * n, f[2], f[3], f[4], g(f[5] + ix * lx), g(f[6] + iy * ly), f[7]
      }
    }
  }' "$bed"
