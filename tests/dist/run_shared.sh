#!/usr/bin/env bash
# `quicksand run` shared among ranks against the same run in one process: every file the run
# writes that holds its physics (history.csv, checkpoint.qs, strip.csv, the cells' VTK frames)
# must be the same bytes, and each particle frame's pieces (one a rank) hold every element.
# usage: run_shared.sh QUICKSAND SCENARIO UNTIL RANKS... [-- RESUME_UNTIL]
#   With "-- T": the last rank count's run is then resumed to T on each rank count below it and
#   on one process, and each compared with one process run straight to T.
#   QS_SET="key=value ...": scenario keys for every run. QS_CAPPED=1: the pressure solves stop
#   at their cap (QS_SET's water.solver_max_iterations), and every run must say so as one
#   process does: one warning, at the same time, and in the summary the same count of steps.
set -euo pipefail
qs=$1 scenario=$2 until=$3
shift 3
ranks=()
resume=""
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then resume=$2; break; fi
  ranks+=("$1")
  shift
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
common=(--threads 1 --vtk --set "specimen.cache_dir=$work/specimens")
# The packing ends on its thresholds, not at --until: cut it at UNTIL instead.
[ "$scenario" = packing ] && common+=(--set "packing.max_time=$until" --set "packing.min_time=$until")
for kv in ${QS_SET:-}; do common+=(--set "$kv"); done
told() {  # $1: a run's log; prints when it warned of the capped solves and their count
  [ "$(grep -c 'warning: by t = .* the pressure solve had stopped' "$1")" = 1 ] || return 0
  grep -o 'warning: by t = [0-9.e+-]*' "$1"
  grep -o "[0-9]* steps' pressure solves stopped" "$1"
}
mpi() { mpirun --allow-run-as-root --oversubscribe -np "$1" "${@:2}"; }
points() { grep -a -h -o 'NumberOfPoints="[0-9]*"' "$@" | tr -dc '0-9\n' | awk '{s += $1} END {print s + 0}'; }
same() {  # $1 $2: the one-process run's folder and a shared run's
  for f in history.csv checkpoint.qs strip.csv $(cd "$1" && ls vtk/cells_*.vti 2>/dev/null); do
    [ -f "$1/$f" ] || continue
    if ! cmp -s "$1/$f" "$2/$f"; then
      echo "FAIL: $2/$f differs from the one-process run's"
      exit 1
    fi
  done
  for v in "$1"/vtk/particles_*.vtp; do
    [ -f "$v" ] || continue
    k=$(basename "$v" .vtp)
    if [ -f "$2/vtk/$k.vtp" ]; then
      got=$(points "$2/vtk/$k.vtp")  # written after a resume in one process
    elif [ -f "$2/vtk/$k.pvtp" ]; then
      got=$(points "$2"/vtk/"$k"_r*.vtp)
    else
      got=none
    fi
    if [ "$got" != "$(points "$v")" ]; then
      echo "FAIL: $2/vtk/$k holds $got elements, not the $(points "$v") of $v"
      exit 1
    fi
  done
}
"$qs" run "$scenario" --until "$until" "${common[@]}" --out "$work/one" >"$work/one.log" 2>&1
for n in "${ranks[@]}"; do
  mpi "$n" "$qs" run "$scenario" --until "$until" "${common[@]}" --out "$work/r$n" >"$work/r$n.log" 2>&1 ||
    { cat "$work/r$n.log"; exit 1; }
  same "$work/one" "$work/r$n"
  echo "$scenario to $until s on $n ranks: the one-process bytes"
  if [ -n "${QS_CAPPED:-}" ]; then
    c1=$(told "$work/one.log") cn=$(told "$work/r$n.log")
    [ -n "$c1" ] && [ "$c1" = "$cn" ] ||
      { echo "FAIL: the capped solves told on $n ranks: '$cn'; in one process: '$c1'"; exit 1; }
    echo "  and it tells the capped solves when and as one process does: $(echo $cn)"
  fi
done
if [ -n "$resume" ]; then
  "$qs" run "$scenario" --until "$resume" "${common[@]}" --out "$work/one" >"$work/one.log" 2>&1
  last=${ranks[-1]}
  for n in $(seq "$last" -1 1); do
    rm -rf "$work/back$n" && cp -r "$work/r$last" "$work/back$n"
    if [ "$n" = 1 ]; then
      "$qs" run "$scenario" --until "$resume" --resume "${common[@]}" --out "$work/back$n" >"$work/back$n.log" 2>&1
    else
      mpi "$n" "$qs" run "$scenario" --until "$resume" --resume "${common[@]}" --out "$work/back$n" \
        >"$work/back$n.log" 2>&1 || { cat "$work/back$n.log"; exit 1; }
    fi
    same "$work/one" "$work/back$n"
    echo "checkpoint of $last ranks resumed to $resume s on $n: the one-process bytes"
  done
fi
