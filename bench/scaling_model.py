#!/usr/bin/env python3
"""The scaling model of docs/scaling.md: the time of one coupled step of a run shared among P
ranks, from costs measured on one machine (the constants below, with the commands that gave
them in docs/scaling.md) and a stated network. Prints the markdown tables of the document.

usage: bench/scaling_model.py
"""
import math

# --- measured here (docs/scaling.md, "What was measured"), one core each ------------------
# quicksand bench --bed build/bed100k_mu0.5.data --threads 1 --steps 600 --warmup 100
# --fluid compare (the 10k bed tiled 5 x 2 by bench/tile_bed.sh; 300 steps each way, dry and
# with water alternating; the 10k bed alone: 1 / 7.149e6, its data in cache)
C_DEM = 1.0 / 5.358e6    # s per particle-step, the DEM step (contacts, neighbours, integration)
# ... with water, its 300 steps: pore-volume 2.823 s and fluid-forces 1.308 s
C_WATER_GRAIN = (2.823 + 1.308) / (1e5 * 300)  # s per particle-step, the water's grain stages
# The pressure step (the solve by tiles, red and black): pore-pressure 1.913 s over those 300
# steps at 16.9 CG iterations a step on 13 000 cells; on 2 ranks 1.16 s over 320 steps a
# rank (its messages apart), so 0.5 ms a step of it was per-cell work outside the solve (the
# grains' carried velocity per cell, the Kozeny-Carman factors, copies), which a rank now does
# for the cells it keeps (its own and its halo), and the rest divides.
C_CELL_KEPT = 0.5e-3 / 13000                          # s per kept cell per step
C_CELL_ITER = (1.913 / 300 - 0.5e-3) / (13000 * 16.9)  # s per cell per CG iteration, divided
ITERS = ((1300, 14.0), (13000, 17.5))  # (cells, CG iterations a step): 10k and 100k beds
COLOURS = 2                             # the tiles' colours (red, black), sweeps per iteration: 2
# mpirun -np 2 quicksand bench --bed bench/beds/bed10k_mu0.5.data --threads 1 --steps 2000
# --warmup 500 (dry): the exchange stage 0.136 s over 2000 steps for 660 ghosts a rank (packing,
# the message, unpacking, repacking the pair records, and the wait for the other rank); a
# ghost's own pair work counted as an owned grain's
C_GHOST = 0.136 / (2000 * 660) + C_DEM          # s per ghost grain per step
BYTES_GHOST = 12 * 8  # bytes per ghost per step: position, velocity, spin, travel
BYTES_CELL = (7 + 8) * 8  # bytes per halo cell per step, to the rank whose halo holds it: the
                          # pore-volume sums (7), the water after the step (8)
HALO_CELLS = 3        # the halo of cells a rank keeps, cells deep (dist/subdomain.cpp)
GRAINS_PER_CELL = 10.0  # the scenarios' and the bench's cells (two mean diameters wide)
HALO_D = 1.5          # halo h = 2 r_max + 2 skin, in mean diameters (r_max = 1.3 r, skin 0.2 r)
PHI = 0.6             # solid fraction of the packing
DEAL_EVERY = 50       # steps between rebuilds (and so dealings)
BYTES_DEAL = 200      # bytes per grain near a cut per dealing

# --- assumed network ------------------------------------------------------------------------
ALPHA = 2.0e-6        # s, latency of a message (InfiniBand-class)
BETA = 10.0e9         # bytes/s per rank, point to point
MEM_CELL = 700        # bytes per cell of the whole grid each rank sizes its arrays for, one thread a
                      # rank: the state (12 doubles) and the workspace (the solver's vectors and
                      # stencil, the faces, one chunk partial of the per-cell sums); with more
                      # threads a partial for each of the 32 chunks, 1.8 kB more


def iterations(cells):
    (c0, i0), (c1, i1) = ITERS
    b = math.log(i1 / i0) / math.log(c1 / c0) if c1 != c0 and i1 != i0 else 0.0
    return i0 * (cells / c0) ** b


def step_time(n, p, plan, length=None):
    """Seconds per step on p ranks, as (compute, ghosts, messages, water), each the slowest
    rank's, for n grains of mean diameter d = 1 in a box of square cross-section.

    plan "built": the pressure solve divided among the ranks by tiles, each rank keeping its
    cells and a halo of HALO_CELLS (their sums and water sent to the ranks whose halo holds
    them); plan "whole": as the build before, every rank's cells sent to every rank and the
    per-cell work done over the whole grid on every rank. Either way the grains in slabs or
    bricks, whichever holds fewer copies (as built).
    length: the box's length in diameters (None: a cube)."""
    density = PHI / (math.pi / 6.0)                 # grains per d^3
    volume = n / density
    side = volume ** (1.0 / 3.0) if length is None else math.sqrt(volume / length)
    length = side if length is None else length
    cells = n / GRAINS_PER_CELL
    log_p = math.log2(p) if p > 1 else 0.0
    it = iterations(cells)
    compute = n / p * (C_DEM + C_WATER_GRAIN)
    # The parts (dist/bricks.h, cutBricks): slabs across the length or q^3 bricks, whichever
    # holds fewer copies.
    width = (GRAINS_PER_CELL / density) ** (1.0 / 3.0)  # a cell's width, d
    halo = HALO_CELLS * width                           # the halo of cells, d
    if p == 1:
        halo_volume, neighbours, cell_halo = 0.0, 0, 0.0
    else:
        edge = (volume / p) ** (1.0 / 3.0)
        slabs = 2.0 * HALO_D * side * side if length / p >= 2 * HALO_D else math.inf
        bricks = (edge + 2 * HALO_D) ** 3 - edge ** 3
        halo_volume, neighbours = (slabs, 2) if slabs <= bricks else (bricks, 26)
        cell_halo = (2.0 * halo * side * side if neighbours == 2
                     else (edge + 2 * halo) ** 3 - edge ** 3) / width ** 3
    ghosts = halo_volume * density
    ghost = ghosts * C_GHOST
    msgs = 0.0
    if p > 1:
        # Each step: the copies (a message to each neighbour), the rebuild vote (an allreduce);
        # every DEAL_EVERY steps a dealing of the grains near the cuts.
        msgs = neighbours * ALPHA + ghosts * BYTES_GHOST / BETA + 2 * ALPHA * log_p
        msgs += (neighbours * ALPHA + ghosts * BYTES_DEAL / BETA) / DEAL_EVERY
    solve = cells / p * it * C_CELL_ITER
    if p > 1:
        # Each iteration: a colour's border values (the tiles' faces on the cut, half of them a
        # colour) after each colour of both sweeps but the forward sweep's last, and two
        # allreduces; after the solve the solution's border, in one exchange. As built, the
        # backward sweep's colour 0 goes with the forward sweep's (its colour 0 reads no other
        # tile): 2 exchanges an iteration with two colours; before, one a colour: 3.
        face_cells = 6 * (cells / p) ** (2.0 / 3.0)
        borders = 2 * COLOURS - 1
        exchanges = borders - (1 if plan != "whole" else 0)
        solve_msgs = (exchanges * neighbours * ALPHA + borders * face_cells / COLOURS * 8 / BETA
                      + 2 * 2 * ALPHA * log_p)
        whole_border = neighbours * ALPHA + face_cells * 8 / BETA
        msgs += it * solve_msgs + whole_border
    if plan == "whole":
        solve += cells * C_CELL_KEPT
        if p > 1:  # every rank's cells to every rank
            msgs += 2 * ALPHA * log_p + cells * BYTES_CELL / BETA
    else:
        solve += (cells / p + cell_halo) * C_CELL_KEPT
        if p > 1:  # the halo cells' sums and water, two messages to each neighbour
            msgs += 2 * neighbours * ALPHA + cell_halo * BYTES_CELL / BETA
    return compute, ghost, msgs, solve


RANKS = [1, 4, 16, 64, 256, 1024, 4096]


def table_strong(plan):
    out = ["| grains | " + " | ".join(f"{p}" for p in RANKS) + " |", "|---|" + "---|" * len(RANKS)]
    for n in [1e4, 1e5, 1e6, 1e7, 1e8]:
        t1 = sum(step_time(n, 1, plan))
        row = [f"10^{int(round(math.log10(n)))}"]
        for p in RANKS:
            side = (n / (PHI / (math.pi / 6.0))) ** (1.0 / 3.0)
            if side / p ** (1.0 / 3.0) < 2 * HALO_D:  # bricks thinner than two halos
                row.append("–")
                continue
            c, g, m, s = step_time(n, p, plan)
            t = c + g + m + s
            mark = "*" if m + s > c + g else ""
            row.append(f"{t * 1e3:.3g} ({t1 / t / p * 100:.0f} %){mark}")
        out.append("| " + " | ".join(row) + " |")
    return "\n".join(out)


def table_weak(plan, per_rank=1e5):
    out = ["| ranks | grains | step, ms | efficiency | grains' work | ghosts | messages | water |",
           "|---|---|---|---|---|---|---|---|"]
    # A cube of 10^5 grains a rank.
    cube = (per_rank / (PHI / (math.pi / 6.0))) ** (1.0 / 3.0)
    t1 = sum(step_time(per_rank, 1, plan))
    for p in RANKS:
        n = per_rank * p
        c, g, m, s = step_time(n, p, plan)
        t = c + g + m + s
        out.append(f"| {p} | {n:.3g} | {t * 1e3:.3g} | {t1 / t * 100:.0f} % | {c * 1e3:.3g} | "
                   f"{g * 1e3:.3g} | {m * 1e3:.3g} | {s * 1e3:.3g} |")
    return "\n".join(out)


def reductions_dominate():
    """Grains a rank below which the distributed CG's reductions cost more than the rest."""
    out = []
    for p in [64, 1024, 4096]:
        lo, hi = 1.0, 1e8
        for _ in range(60):
            mid = math.sqrt(lo * hi)
            n = mid * p
            c, g, m, s = step_time(n, p, "built")
            it = iterations(n / GRAINS_PER_CELL)
            red = it * 2 * 2 * ALPHA * math.log2(p)
            if red > c + g + s:
                lo = mid
            else:
                hi = mid
        out.append(f"{p} ranks: below {hi:.3g} grains a rank")
    return "; ".join(out)


def memory_note():
    out = []
    for n in [1e6, 1e7, 1e8]:
        cells = n / GRAINS_PER_CELL
        out.append(f"{n:.0e} grains: {cells * MEM_CELL / 1e9:.2f} GB of grid on every rank")
    return "; ".join(out)


if __name__ == "__main__":
    print("Strong scaling, ms a step (efficiency), as built (the solve divided, a halo of cells):\n")
    print(table_strong("built"))
    print("\nStrong scaling, ms a step (efficiency), the grid's state whole on every rank (before):\n")
    print(table_strong("whole"))
    print("\nWeak scaling, 10^5 grains a rank (a cube each), as built:\n")
    print(table_weak("built"))
    print("\nWeak scaling, 10^5 grains a rank (a cube each), the grid's state whole (before):\n")
    print(table_weak("whole"))
    print("\nThe CG's reductions dominate: " + reductions_dominate())
    print("\n" + memory_note())
