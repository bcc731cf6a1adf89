"""The folders a training makes before it may be refused, and their removal when it is.

A refused training leaves nothing it created. Before a run directory is made (by Hydra, or by
``run_training``), ``outermost_new(path)`` notes the outermost folder that making ``path`` creates:
``None`` when ``path`` exists already, and then nothing of it is ever removed (a ``resume=``
target, a ``hydra.run.dir`` that was there). On a refusal, ``remove_made(path, outermost)``
removes ``path`` and the folders above it up to ``outermost`` that are left empty (one that now
holds something else, e.g. another run of the same day, stays).

A sweep's job folder (``<sweep dir>/<job number>``, named by Hydra, never by the user) is removed
when it holds nothing but what Hydra writes for a job (``only_hydra_files``), and the sweep folder,
when this multirun made it, once it holds no job folder (``remove_empty_sweep``).

``MadeFolders`` is the Hydra callback (conf/config.yaml, ``hydra.callbacks``) that takes the notes
when a run or a multirun starts, into ``MADE`` (this module's, so that ``python -m etsac.train``,
whose module is ``__main__``, reads the same notes).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

# name -> (path, outermost_new(path) noted before Hydra made it): "run" the run directory, "hydra"
# its .hydra (or .hydra_resume/<time>) folder, "log" the job's log; "sweep" a multirun's folder.
MADE: dict[str, tuple[Path, Path | None]] = {}

# What Hydra writes into a job's folder before the task starts: its config files and the job's log.
HYDRA_FILES = frozenset({"config.yaml", "hydra.yaml", "overrides.yaml"})


def outermost_new(path: str | Path) -> Path | None:
    """The outermost folder that ``mkdir -p path`` would create (``path`` itself or an ancestor,
    absolute), or ``None`` when ``path`` exists."""
    path = Path(path).absolute()
    if path.exists():
        return None
    outermost = path
    while not outermost.parent.exists():
        outermost = outermost.parent
    return outermost


def remove_made(path: str | Path, outermost: Path | None) -> None:
    """Remove ``path`` (a folder or file made since ``outermost_new`` returned ``outermost``) and the empty
    folders above it up to ``outermost``; nothing when ``outermost`` is ``None``."""
    if outermost is None:
        return
    path = Path(path).absolute()
    if path.is_dir():
        shutil.rmtree(path, ignore_errors=True)
    else:
        path.unlink(missing_ok=True)
    folder = path.parent
    while folder == outermost or outermost in folder.parents:
        try:
            folder.rmdir()  # only when empty
        except OSError:
            return
        folder = folder.parent


def only_hydra_files(job_dir: str | Path, log_name: str) -> bool:
    """Whether ``job_dir`` holds nothing but Hydra's files of a job: ``.hydra/`` with its three
    config files and the job's log ``log_name`` (empty or not)."""
    job_dir = Path(job_dir)
    if not job_dir.is_dir():
        return False
    for entry in job_dir.iterdir():
        if entry.name == ".hydra" and entry.is_dir():
            if not {p.name for p in entry.iterdir()} <= HYDRA_FILES:
                return False
        elif entry.name != log_name or not entry.is_file():
            return False
    return True


def note(name: str, path: str | Path) -> None:
    """Note ``path`` under ``name`` in ``MADE``, before it is made."""
    MADE[name] = (Path(path).absolute(), outermost_new(path))


def keep_made() -> None:
    """Forget the run's notes once it trains: from then on what it made is its output, never removed."""
    for name in ("run", "hydra", "log"):
        MADE.pop(name, None)


def remove_refused_run() -> None:
    """Remove what Hydra made for the run noted in ``MADE`` (its Hydra files and log, and the run
    directory itself when it is new); a folder or file that existed before stays."""
    for name in ("hydra", "log", "run"):
        if name in MADE:
            remove_made(*MADE[name])


def remove_refused_job(job_dir: str | Path, log_name: str) -> None:
    """Remove a refused sweep job's folder when it holds nothing but Hydra's files (``only_hydra_files``)."""
    if only_hydra_files(job_dir, log_name):
        shutil.rmtree(job_dir, ignore_errors=True)


def remove_empty_sweep() -> None:
    """Remove the multirun's folder noted in ``MADE`` (and the empty folders above it that it made)
    when it holds no job folder, only Hydra's ``multirun.yaml``."""
    if "sweep" not in MADE:
        return
    sweep, outermost = MADE["sweep"]
    if sweep.is_dir() and {p.name for p in sweep.iterdir()} <= {"multirun.yaml"}:
        remove_made(sweep, outermost)


class MadeFolders(Callback):
    """Hydra callback: note the run directory (with its Hydra folder and log) or the sweep folder
    before Hydra makes them, so that a refused run can remove what it created."""

    def on_run_start(self, config: DictConfig, **kwargs) -> None:
        run_dir = Path(str(config.hydra.run.dir))
        note("run", run_dir)
        if config.hydra.output_subdir is not None:
            note("hydra", run_dir / str(config.hydra.output_subdir))
        note("log", run_dir / f"{config.hydra.job.name}.log")

    def on_multirun_start(self, config: DictConfig, **kwargs) -> None:
        note("sweep", Path(str(config.hydra.sweep.dir)))
