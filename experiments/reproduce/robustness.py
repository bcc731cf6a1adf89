"""Robustness curves of trained policies and APF: success against one disturbance magnitude at a time.

Every policy is evaluated with ``python -m etsac.evaluate ... disturbance=none grid.scenario.<field>=...``
on the paper's simulator plus one magnitude (the same 1,000 episodes at every point), over four axes:
the ocean current's speed (direction drawn per episode), the sonar's range noise, the actuator
delay, and the effectiveness of one input (drawn per episode). A run trained with
``disturbance=randomised`` is thus evaluated on exactly the conditions of a run trained without.

    python experiments/reproduce/robustness.py --scenario static2d \\
        --policy plain=runs/robust/static2d-none --policy randomised=runs/robust/static2d-randomised \\
        --apf --out runs/robust/eval-static2d --figure docs/figures/robustness-static2d.png

Writes ``<out>/<axis>/<label>/robustness.csv`` (and .json) per axis and policy, prints a table of
success rates per point, and draws one panel per axis (one line per policy, 95% intervals shaded).
An evaluation whose robustness.csv exists is not run again (``--again`` runs it again).
"""

from __future__ import annotations

import argparse
import csv
import subprocess
import sys
from pathlib import Path

from matplotlib.figure import Figure

from etsac.plotting.robustness import draw_robustness, read_robustness_csv

# (name, grid field, values, axis label)
AXES = (
    ("current", "disturbance.current.speed", "0,0.25,0.5,0.75,1.0,1.5", "current speed (m/s)"),
    ("range_noise", "disturbance.sensors.range_noise_std", "0,0.3,0.6,1.0", "sonar range noise (m)"),
    ("delay", "disturbance.actuator.delay_steps", "0,1,2,3", "actuator delay (control periods)"),
    ("effectiveness", "disturbance.actuator.weak_input", "1.0,0.7,0.5,0.3", "effectiveness of one input"),
)


def evaluate(label: str, source: list[str], field: str, values: str, out: Path, episodes: int, again: bool) -> Path:
    """Run one grid evaluation (unless its robustness.csv exists); returns the csv."""
    csv_path = out / "robustness.csv"
    if csv_path.is_file() and not again:
        return csv_path
    command = [
        sys.executable,
        "-m",
        "etsac.evaluate",
        *source,
        "disturbance=none",
        f"episodes={episodes}",
        f"grid.scenario.{field}={values}",
        f"out={out}",
    ]
    print("$ " + " ".join(command[1:]), flush=True)
    subprocess.run(command, check=True)
    return csv_path


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", required=True, help="the scenario of the runs (and of APF)")
    parser.add_argument(
        "--policy",
        action="append",
        default=[],
        metavar="LABEL=RUN_DIR",
        help="a trained run (its latest.pt unless --which best); repeat for several",
    )
    parser.add_argument("--which", default="latest", choices=("latest", "best"))
    parser.add_argument("--apf", action="store_true", help="also evaluate the APF baseline")
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--axes", nargs="*", default=[a[0] for a in AXES], choices=[a[0] for a in AXES])
    parser.add_argument("--out", type=Path, required=True, help="folder of the evaluations")
    parser.add_argument("--figure", type=Path, default=None, help="PNG of the panels (default <out>/robustness.png)")
    parser.add_argument("--again", action="store_true", help="evaluate again where results exist")
    args = parser.parse_args()

    sources = []
    for item in args.policy:
        label, sep, run = item.partition("=")
        if not sep or not Path(run).is_dir():
            parser.error(f"--policy must be LABEL=RUN_DIR with an existing run directory, got '{item}'.")
        sources.append((label, [f"run={run}", f"which={args.which}"]))
    if args.apf:
        sources.append(("APF", ["policy=apf", f"scenario={args.scenario}"]))
    if not sources:
        parser.error("give at least one --policy or --apf.")

    axes = [a for a in AXES if a[0] in args.axes]
    tables: dict[str, list] = {}
    for name, field, values, _ in axes:
        tables[name] = [
            read_robustness_csv(
                evaluate(label, source, field, values, args.out / name / label, args.episodes, args.again)
            )
            for label, source in sources
        ]

    labels = [label for label, _ in sources]
    print(f"\nsuccess rate, {args.scenario}, {args.episodes} episodes per point ({args.which}.pt for the runs)")
    for name, field, _, axis_label in axes:
        print(f"\n{axis_label} ({field})")
        print("| value | " + " | ".join(labels) + " |")
        print("|---|" + "---|" * len(labels))
        column = "scenario." + field
        for j, row in enumerate(tables[name][0].rows):
            cells = [f"{float(t.rows[j]['success_rate']):.1%}" for t in tables[name]]
            print(f"| {row[column]} | " + " | ".join(cells) + " |")

    rows = (len(axes) + 1) // 2
    fig = Figure(figsize=(11, 3.8 * rows), layout="constrained")
    panels = fig.subplots(rows, 2, squeeze=False).flatten()
    for ax, (name, _, _, axis_label) in zip(panels, axes):
        draw_robustness(ax, tables[name], labels, title=f"{args.scenario}: {axis_label}")
        ax.set_xlabel(axis_label)
    for ax in panels[len(axes) :]:
        ax.set_visible(False)
    figure = args.figure or args.out / "robustness.png"
    figure.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure, dpi=110)
    print(f"\nwrote {figure}")
    with open(args.out / "success.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["axis", "value", *labels])
        for name, field, _, _ in axes:
            for j, row in enumerate(tables[name][0].rows):
                writer.writerow([name, row["scenario." + field], *(t.rows[j]["success_rate"] for t in tables[name])])
    return 0


if __name__ == "__main__":
    sys.exit(main())
