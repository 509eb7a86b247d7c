#!/usr/bin/env bash
# Side-by-side throughput of quicksand's DEM step and LAMMPS's gran/hooke/history on the same
# settled bed (bench/beds/README.md), alternating runs so machine noise hits both alike.
# usage: bench/compare_lammps.sh [BED] [STEPS] [ROUNDS]
#   BED: a data file, or 100k for the 10k pour bed tiled 5 x 2 (made by bench/tile_bed.sh).
# Needs LAMMPS (apt-get install -y --no-install-recommends lammps openmpi-bin) and build/quicksand.
set -euo pipefail
. "$(dirname "$0")/bed_setup.sh"  # root, peers, qs, tmp, benchArgs, lammpsRate
benchArgs "$peers/bed10k_mu0.5.data" 5000 1000 "$@"

qs_rate() {  # $1 = threads
  "$qs" bench --bed "$bed" --threads "$1" --steps "$steps" --warmup $warm | awk '/particle-steps/ {print $2}'
}

echo "bed: $bed  ($atoms spheres, $steps timed steps after $warm warm-up, $rounds rounds)"
printf "%-6s %-8s %14s %14s %8s\n" round threads quicksand LAMMPS ratio
for r in $(seq 1 "$rounds"); do
  for t in 1 2; do
    q=$(qs_rate $t)
    l=$(lammpsRate $t)
    ratio=$(awk -v a="$q" -v b="$l" 'BEGIN {printf "%.2f", a / b}')
    printf "%-6s %-8s %14s %14s %8s\n" "$r" "$t" "$q" "$l" "$ratio"
    echo "$t $ratio" >>"$tmp/ratios"
  done
done
# Per thread count: the ratios' range and median, and in how many rounds quicksand was at least
# as fast as LAMMPS.
for t in 1 2; do
  awk -v t=$t '$1 == t {print $2}' "$tmp/ratios" | sort -g | awk -v t=$t '
    {r[NR] = $1; if ($1 >= 1) k++}
    END {m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
         printf "%d thread(s): ratio %.2f-%.2f, median %.2f, at least 1 in %d of %d rounds\n",
                t, r[1], r[NR], m, k, NR}'
done
