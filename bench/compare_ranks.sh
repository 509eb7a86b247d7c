#!/usr/bin/env bash
# A run shared among ranks against threads and against LAMMPS on the same bed, alternating
# rounds so machine noise hits all alike: quicksand 1 rank x 2 threads, quicksand 2 ranks x 1
# thread, LAMMPS 2 ranks, and quicksand 2 ranks with the pore water against the same ranks dry
# (the coupled step against the DEM step: bench --fluid compare, the two alternating within one
# run).
# usage: bench/compare_ranks.sh [BED] [STEPS] [ROUNDS]   (BED: a data file, or 100k)
set -euo pipefail
. "$(dirname "$0")/bed_setup.sh"  # root, peers, qs, tmp, benchArgs, lammpsRate
benchArgs 100k 1000 200 "$@"
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
rate() { awk '/^particle-steps/ {print $2}'; }
echo "bed: $bed ($atoms spheres, $steps timed steps after $warm, $rounds rounds)"
printf "%-6s %14s %14s %14s %14s %14s\n" round "1r x 2t" "2r x 1t" "LAMMPS 2r" "2r x 1t water" "water/dry"
for r in $(seq 1 "$rounds"); do
  a=$("$qs" bench --bed "$bed" --threads 2 --steps "$steps" --warmup $warm | rate)
  b=$(OMP_NUM_THREADS=1 "${mpi[@]}" "$qs" bench --bed "$bed" --threads 1 --steps "$steps" --warmup $warm | rate)
  l=$(lammpsRate 2)
  c=$(OMP_NUM_THREADS=1 "${mpi[@]}" "$qs" bench --bed "$bed" --threads 1 --steps "$steps" --warmup $warm --fluid compare)
  w=$(echo "$c" | rate)
  q=$(echo "$c" | sed -n 's/.*with water\/dry \([0-9.]*\)).*/\1/p')
  printf "%-6s %14s %14s %14s %14s %14s\n" "$r" "$a" "$b" "$l" "$w" "$q"
  echo "$a $b $l $w $q" >>"$tmp/rows"
done
# Medians and ranges of the ratios over the rounds.
ratio() {  # $1: awk expression of the row's fields; $2: label
  awk "{print $1}" "$tmp/rows" | sort -g | awk -v label="$2" '
    {r[NR] = $1}
    END {m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
         printf "%s: median %.2f (%.2f-%.2f)\n", label, m, r[1], r[NR]}'
}
ratio '$2 / $1' "2 ranks / 1 rank x 2 threads"
ratio '$2 / $3' "2 ranks / LAMMPS 2 ranks"
ratio '$5' "coupled / DEM-only on 2 ranks (alternating)"
