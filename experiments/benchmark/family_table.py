"""The markdown table of the benchmark's layout families (docs/benchmark.md, "The families"): each
family's named difficulty parameters per tier, its narrowest passage, its obstacle slots.

    python experiments/benchmark/family_table.py
"""

from __future__ import annotations

import math

from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import FAMILIES

UNSAFE_WIDTH = 2 * (1.0 + 3.0)  # 2 (rho_c + rho_s) of Table 2, m


def value(v) -> str:
    return f"{v[0]:g}-{v[1]:g}" if isinstance(v, tuple) else f"{v:g}"


def main() -> None:
    print(
        "| family | dim | movers | K | parameter (harder: +/-) | easy | medium | hard "
        "| narrowest passage easy / medium / hard (m) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for f in FAMILIES.values():
        narrow = [f.narrowest(f.tiers[t]) for t in TIERS]
        cell = " / ".join("open" if math.isinf(n) else (f"**{n:g}**" if n < UNSAFE_WIDTH else f"{n:g}") for n in narrow)
        first = True
        for name, sign in f.harder.items():
            row = [value(f.tiers[t][name]) for t in TIERS]
            head = f"`{f.name}` | {f.dim}D | {'yes' if f.moving else 'no'} | {f.slots}" if first else " | | |"
            tail = cell if first else ""
            print(f"| {head} | `{name}` ({'+' if sign > 0 else '-'}) | {' | '.join(row)} | {tail} |")
            first = False


if __name__ == "__main__":
    main()
