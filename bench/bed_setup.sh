# What the bench scripts share (sourced by compare_lammps.sh and compare_ranks.sh): the paths,
# a scratch folder, the bed a name stands for, and a LAMMPS run's rate on it.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
peers="$root/bench/beds"
qs="$root/build/quicksand"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The bed file for $1: a data file, or 100k for the 10k pour bed tiled 5 x 2 (bench/tile_bed.sh).
resolveBed() {
  local bed=$1
  if [ "$bed" = 100k ]; then
    bed="$root/build/bed100k_mu0.5.data"
    [ -f "$bed" ] || "$root/bench/tile_bed.sh" "$peers/bed10k_mu0.5.data" 5 2 >"$bed"
  fi
  readlink -f "$bed"
}

# The scripts' arguments [BED] [STEPS] [ROUNDS] after their defaults $1 $2 and warm-up $3: sets
# bed, steps, rounds (3 by default), warm and atoms.
benchArgs() {
  bed=$(resolveBed "${4:-$1}")
  steps=${5:-$2}
  rounds=${6:-3}
  warm=$3
  atoms=$(awk '/atoms/ {print $1; exit}' "$bed")
}

# LAMMPS's particle-steps/s on $bed over $steps steps after $warm, on $1 ranks (1: no mpirun).
lammpsRate() {
  local log="$tmp/lmp.log" atoms
  atoms=$(awk '/atoms/ {print $1; exit}' "$bed")
  local run=(lmp -in "$peers/lammps_bench.in" -var in "$bed" -var nwarm "$warm" -var nsteps "$steps")
  [ "$1" = 1 ] || run=(mpirun --allow-run-as-root -np "$1" "${run[@]}")
  (cd "$tmp" && "${run[@]}" >"$log" 2>&1)
  awk -v n="$atoms" -v s="$steps" '/^Loop time/ {k++; if (k == 2) printf "%.4g\n", n * s / $4}' "$log"
}
