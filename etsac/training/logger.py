"""Where a run's numbers go: TensorBoard events under ``tb/`` and two CSV files beside them.

Namespaces (every key is defined in docs/logging.md): ``train/`` (episodes of the training
vehicles), ``eval/`` (the periodic evaluation), ``loss/`` and ``sac/`` (the agent's update
metrics, interval means), ``env/`` (reward components, event-flag rates and outcomes of the
training vehicles), ``perf/`` (throughput). ``eval.csv`` holds one row per evaluation with the
columns of ``EVAL_COLUMNS``; ``train.csv`` one row per log interval with ``TRAIN_COLUMNS``.

The logger only receives plain Python numbers; it never sees the agent or the environment.
On resume, rows and events after the checkpoint's step are dropped (``CsvTable.purge_after`` and
``trim_events_after``), so that a run killed between two checkpoints and resumed has each step
once. The events are trimmed in the files themselves rather than with SummaryWriter's
``purge_step``: that one writes a restart marker which every TensorBoard reader reports with a
"Detected out of order event.step" warning.
"""

from __future__ import annotations

import csv
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from etsac import run_directory as files
from etsac.agent import UPDATE_METRICS
from etsac.evaluation.report import EVAL_COLUMNS, SELECTION_COLUMNS
from etsac.sim.task.reward import REWARD_TERMS

TRAIN_COLUMNS = (
    "step",
    "env_steps",
    "updates",
    "wall_time",
    "train/episode_return",
    "train/episode_length",
    "train/episodes",
    "train/buffer_size",
    "train/learning_started",
    *UPDATE_METRICS,
    "env/reward",
    *(f"env/{term}" for term in REWARD_TERMS),  # every reward term (etsac/sim/task/reward.py)
    "env/E_d_rate",
    "env/E_r_rate",
    "env/clearance",
    "env/episodes",
    "env/success_rate",
    "env/collision_rate",
    "env/collision_static_rate",
    "env/collision_moving_rate",
    "env/out_of_area_rate",
    "env/timeout_rate",
    "perf/steps_per_s",
    "perf/updates_per_s",
    "perf/env_steps_per_s",
)


class CsvTable:
    """An append-only CSV file with a fixed header; missing values are written empty."""

    def __init__(self, path: Path, columns: tuple[str, ...]):
        self.path = Path(path)
        self.columns = columns
        if self.path.exists():
            with open(self.path, newline="") as handle:
                header = next(csv.reader(handle), None)
            if header is not None and tuple(header) != columns:
                if not set(header) < set(columns):
                    raise ValueError(f"{self.path} has columns {header}, expected {list(columns)}.")
                self._add_columns()  # a table of an older version: the new columns, empty in its rows
        else:
            with open(self.path, "w", newline="") as handle:
                csv.writer(handle).writerow(columns)

    def _add_columns(self) -> None:
        """Rewrite the file (atomically) with this table's header; the columns it lacked stay empty."""
        self._rewrite(self.rows())

    def _rewrite(self, rows: list[dict[str, str]]) -> None:
        temporary = self.path.with_name(self.path.name + ".tmp")
        with open(temporary, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=self.columns)
            writer.writeheader()
            writer.writerows(rows)
        temporary.replace(self.path)

    def append(self, row: Mapping[str, float]) -> None:
        with open(self.path, "a", newline="") as handle:
            csv.writer(handle).writerow([_cell(row.get(name)) for name in self.columns])

    def rows(self) -> list[dict[str, str]]:
        with open(self.path, newline="") as handle:
            return list(csv.DictReader(handle))

    def purge_after(self, step: int) -> None:
        """Drop rows whose ``step`` is beyond ``step`` (rewritten atomically)."""
        self._rewrite([row for row in self.rows() if int(row["step"]) <= step])


def _cell(value: float | None) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, int):
        return str(value)
    return repr(float(value))


def trim_events_after(tb_dir: Path, step: int) -> int:
    """Drop the TensorBoard events whose step is beyond ``step`` from every events file in ``tb_dir``.

    Each file that holds such events is rewritten atomically with the other records kept byte for
    byte (a record cut short by a kill is dropped too). Returns the number of events dropped.
    """
    from tensorboard.backend.event_processing.event_file_loader import RawEventFileLoader
    from tensorboard.compat.proto.event_pb2 import Event
    from tensorboard.summary.writer.record_writer import RecordWriter

    dropped = 0
    for path in sorted(Path(tb_dir).glob("events.out.tfevents.*")):
        records = list(RawEventFileLoader(str(path)).Load())
        kept = [record for record in records if Event.FromString(record).step <= step]
        if len(kept) == len(records) and path.stat().st_size == _framed_size(records):
            continue
        dropped += len(records) - len(kept)
        temporary = path.with_name(path.name + ".tmp")
        with open(temporary, "wb") as handle:
            writer = RecordWriter(handle)
            for record in kept:
                writer.write(record)
            writer.flush()
        temporary.replace(path)
    return dropped


def _framed_size(records: list[bytes]) -> int:
    """Bytes a TFRecord file of these records takes (8-byte length, 4+4 bytes of CRC per record)."""
    return sum(len(record) + 16 for record in records)


class Logger:
    """TensorBoard (``tb/``, optional) plus ``eval.csv`` and ``train.csv`` in ``run_dir``.

    Args:
        run_dir: the run directory. tensorboard: write events. purge_step: on resume, the
            checkpoint's step: CSV rows and TensorBoard events after it are dropped.
    """

    def __init__(self, run_dir: Path, tensorboard: bool = True, purge_step: int | None = None):
        self.run_dir = Path(run_dir)
        self.run_dir.mkdir(parents=True, exist_ok=True)
        self.eval_table = CsvTable(self.run_dir / files.EVAL_CSV, EVAL_COLUMNS)
        self.train_table = CsvTable(self.run_dir / files.TRAIN_CSV, TRAIN_COLUMNS)
        self.selection_table = CsvTable(self.run_dir / files.SELECTION_CSV, SELECTION_COLUMNS)
        if purge_step is not None:
            for table in (self.eval_table, self.train_table, self.selection_table):
                table.purge_after(purge_step)
        self.writer = None
        if tensorboard:
            from torch.utils.tensorboard import SummaryWriter

            if purge_step is not None:
                trim_events_after(self.run_dir / files.TENSORBOARD, purge_step)
            self.writer = SummaryWriter(log_dir=str(self.run_dir / files.TENSORBOARD))

    def log_train(self, step: int, row: Mapping[str, float]) -> None:
        """One log interval: scalars with a namespace go to TensorBoard, everything to train.csv."""
        if self.writer is not None:
            for key, value in row.items():
                if "/" in key and value is not None:
                    self.writer.add_scalar(key, value, step)
        self.train_table.append({**row, "step": step})

    def log_eval(self, step: int, row: Mapping[str, float], eval_scalars: Mapping[str, float]) -> None:
        """One evaluation: the ``eval.csv`` row and the ``eval/`` scalars; then flush."""
        self.eval_table.append({**row, "step": step})
        if self.writer is not None:
            for key, value in eval_scalars.items():
                self.writer.add_scalar(f"eval/{key}", value, step)
        self.flush()

    def log_selection(self, step: int, row: Mapping[str, float]) -> None:
        """One selection evaluation of best.pt: the ``selection.csv`` row and ``select/`` scalars."""
        self.selection_table.append({**row, "step": step})
        if self.writer is not None:
            for key in ("success_rate", "safe_success_rate", "return_mean"):
                self.writer.add_scalar(f"select/{key}", row[key], step)

    def log_image(self, tag: str, image: np.ndarray, step: int) -> None:
        """An (H, W, 3) uint8 image, e.g. a trajectory figure."""
        if self.writer is not None:
            self.writer.add_image(tag, image, step, dataformats="HWC")

    def log_text(self, tag: str, text: str, step: int = 0) -> None:
        if self.writer is not None:
            # TensorBoard renders text as markdown: indent by four spaces to keep YAML verbatim.
            self.writer.add_text(tag, "\n".join("    " + line for line in text.splitlines()), step)

    def log_hparams(self, hparams: Mapping[str, object], metrics: Mapping[str, float]) -> None:
        """The run's hyperparameters with its final metrics (TensorBoard's HPARAMS tab)."""
        if self.writer is not None:
            self.writer.add_hparams(dict(hparams), dict(metrics), run_name=".")

    def flush(self) -> None:
        if self.writer is not None:
            self.writer.flush()

    def close(self) -> None:
        if self.writer is not None:
            self.writer.close()
            self.writer = None
