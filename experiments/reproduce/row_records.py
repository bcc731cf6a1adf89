"""The leaderboard's rows as records (benchmark.py): what each row of a scenario's section was drawn
from, written beside its figure (``<figures>/leaderboard-<scenario>.json``), so that a later
``benchmark.py --keep`` can add or rerun rows without the runs of the others.

A record holds, per row, its label, kind, command, note and the metrics the section shows of each
seed (``RECORDED``, per cell and over the split), not the episodes: a kept row's numbers are as they
were written, and no GIF is drawn of it (its runs may be gone); a GIF recorded for a family is kept
while its row stays the family's best entry. The record names the split's layout subset; ``--keep``
refuses the records of another subset.
"""

from __future__ import annotations

import datetime
import json
from pathlib import Path

from leaderboard import WHOLE_METRICS, Result, Row

from etsac.atomic import atomic_write_text

VERSION = 1
RECORDED = ("episodes", *(key for key, *_ in WHOLE_METRICS))  # the metrics the section shows, per cell and split


def records_path(figures: Path, scenario: str) -> Path:
    return figures / f"leaderboard-{scenario}.json"


def today() -> str:
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")


def metrics_record(metrics: dict) -> dict:
    """The section's metrics of one cell or split (``RECORDED``), floats to 6 decimals."""
    return {key: round(v, 6) if isinstance(v, float) else v for key, v in metrics.items() if key in RECORDED}


def row_record(row: Row, note: str) -> dict:
    results = [
        {
            "name": r.name,
            "cells": {cell: metrics_record(m) for cell, m in r.cells.items()},
            "whole": metrics_record(r.whole),
        }
        for r in row.results
    ]
    return {"label": row.label, "learned": row.learned, "command": row.command, "source": row.source,
            "note": note, "written": row.kept or today(), "results": results}  # fmt: skip


def recorded_row(record: dict) -> Row:
    """A kept row: its recorded results (no outcomes), note and day."""
    results = [Result(r["name"], r["cells"], r["whole"]) for r in record["results"]]
    return Row(record["label"], record["learned"], record["command"], results, record["source"],
               note=record["note"], kept=record["written"])  # fmt: skip


def read_records(path: Path) -> dict | None:
    """The records file at ``path``, or ``None`` where there is none."""
    if not path.is_file():
        return None
    records = json.loads(path.read_text())
    if records.get("version") != VERSION:
        raise ValueError(f"{path} is not a leaderboard record of version {VERSION}; write it again without --keep.")
    return records


def gif_record(gif: dict) -> dict:
    return {**gif, "row": gif["row"].label, "gif": Path(gif["gif"]).name}


def write_records(path: Path, section: dict, rows: list[Row], notes: dict, gifs: list[dict]) -> None:
    """Write every row of a scenario's section (``section``: its scenario, layouts, cells and layouts per
    cell; ``notes``: label -> a learned row's note line) and the GIF entries of its families (``gifs``,
    as the section lists them), atomically."""
    entries = [row_record(row, row.note if row.kept else notes.get(row.label, "")) for row in rows]
    record = {"version": VERSION, **section, "rows": entries, "gifs": [gif_record(g) for g in gifs]}
    atomic_write_text(path, json.dumps(record, separators=(",", ":")) + "\n")


def merged_rows(evaluated: list[Row], records: dict | None) -> list[Row]:
    """The rows of a section with ``--keep``: the recorded rows in their order, each replaced by the row
    of the same label evaluated now, then the evaluated rows the records lack; baselines first."""
    if records is None:
        return evaluated
    fresh = {row.label: row for row in evaluated}
    rows = [fresh.pop(r["label"], None) or recorded_row(r) for r in records["rows"]]
    rows += list(fresh.values())
    return sorted(rows, key=lambda row: row.learned)  # stable: the order within each kind stays


def kept_gifs(records: dict | None, rows: list[Row], figures: Path) -> dict[str, dict]:
    """The recorded GIF entries by family, as the section lists them (their row a kept one of ``rows``,
    their file in ``figures``)."""
    if records is None:
        return {}
    by_label = {row.label: row for row in rows if row.kept}
    return {
        g["family"]: {**g, "row": by_label[g["row"]], "gif": figures / g["gif"]}
        for g in records.get("gifs", [])
        if g["row"] in by_label and (figures / g["gif"]).is_file()
    }
