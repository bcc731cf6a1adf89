"""The run directory of ``etsac.train``: its file names, what a run and a study are, which
checkpoint a run's name stands for, whether it finished, and the study checkpoint's reader.

A run directory (one learner, ``seed=<n>``)::

    config.yaml            the resolved config
    eval.csv               one row per periodic evaluation (Sec. 4)
    train.csv              one row per log interval
    selection.csv          one row per selection evaluation of best.pt
    tb/                    TensorBoard events
    train.log              Hydra's log of the job
    .hydra/overrides.yaml  the command-line overrides
    checkpoints/latest.pt  the last checkpoint: the final policy once the run finished
    checkpoints/best.pt    the selected policy
    evaluation/<name>/     what ``etsac.evaluate`` wrote for this run
    figures/               what ``etsac.plot`` drew of this run alone

A study directory (``seeds=[s_1, ..., s_S]``) holds ``study.yaml`` (its seeds and learner folders),
``checkpoints/study.pt`` (every learner's checkpoint in one file, format ``etsac-study-v1``) and
one run directory per learner, ``seed<s_k>/``, in the single-run layout above.

Every other module names these files through this one. Below ``etsac.training`` and
``etsac.evaluation``; it imports only ``etsac.checkpoint``, and that only when a checkpoint is
read (so that readers of the CSV files, e.g. the plots, do not load torch).
"""

from __future__ import annotations

from pathlib import Path

import yaml

CHECKPOINTS = "checkpoints"
LATEST = "latest.pt"
BEST = "best.pt"
CONFIG = "config.yaml"
EVAL_CSV = "eval.csv"
TRAIN_CSV = "train.csv"
SELECTION_CSV = "selection.csv"
TENSORBOARD = "tb"
HYDRA = ".hydra"
OVERRIDES = "overrides.yaml"
EVALUATION = "evaluation"
FIGURES = "figures"
TRAIN_LOG = "train.log"
STUDY_FILE = "study.yaml"
STUDY_CHECKPOINT = "study.pt"
STUDY_FORMAT = "etsac-study-v1"

WHICH = ("latest", "best")  # the checkpoints a run's name can stand for; latest is the default
DEFAULT_WHICH = "latest"


def checkpoints_dir(run: str | Path) -> Path:
    """``<run>/checkpoints``."""
    return Path(run) / CHECKPOINTS


def checkpoint_of(run: str | Path, which: str = DEFAULT_WHICH) -> Path:
    """The checkpoint a path stands for: a run directory's ``checkpoints/<which>.pt`` (``latest``,
    the final policy, unless ``which="best"``), or ``run`` itself when it is not a directory.

    Existence is not checked (callers say what is missing); an unknown ``which`` raises
    ``ValueError`` with one sentence.
    """
    if which not in WHICH:
        raise ValueError(f"which must be 'best' or 'latest', got '{which}'.")
    run = Path(run)
    return checkpoints_dir(run) / f"{which}.pt" if run.is_dir() else run


def run_of_checkpoint(checkpoint: str | Path) -> Path | None:
    """The run directory of ``<run>/checkpoints/<file>.pt``, or ``None`` for a loose checkpoint."""
    parent = Path(checkpoint).resolve().parent
    return parent.parent if parent.name == CHECKPOINTS else None


def study_checkpoint(study: str | Path) -> Path:
    """``<study>/checkpoints/study.pt``."""
    return checkpoints_dir(study) / STUDY_CHECKPOINT


def resume_checkpoint(run: str | Path) -> Path:
    """The file ``resume=<run>`` continues from: a study's ``study.pt``, else ``latest.pt``."""
    return study_checkpoint(run) if is_study(run) else checkpoints_dir(run) / LATEST


def is_run(path: str | Path) -> bool:
    """Whether ``path`` is a run directory with a checkpoint folder (``config.yaml`` and ``checkpoints/``)."""
    path = Path(path)
    return (path / CONFIG).is_file() and checkpoints_dir(path).is_dir()


def is_study(path: str | Path) -> bool:
    """Whether ``path`` is a study directory (it holds ``study.yaml``)."""
    return (Path(path) / STUDY_FILE).is_file()


def holds_run(path: str | Path) -> bool:
    """Whether ``path`` already holds a training run or a study, finished or not (a new run
    must not write there)."""
    path = Path(path)
    return checkpoints_dir(path).exists() or (path / EVAL_CSV).exists() or is_study(path)


def learner_folder(seed: int) -> str:
    """The folder of the learner of ``seed`` inside a study directory."""
    return f"seed{seed}"


def learner_dirs(study: str | Path) -> list[Path]:
    """The run directories of a study's learners, in the order of its seeds (from ``study.yaml``)."""
    study = Path(study)
    record = yaml.safe_load((study / STUDY_FILE).read_text())
    return [study / folder for folder in record["learners"]]


def init_checkpoints(init_from: str | Path, seeds: list[int] | None) -> list[Path]:
    """The checkpoints ``init_from=`` starts a new run's learners from, one per seed of ``seeds`` (one
    for a single run, ``seeds=None``): a study's own learner of each seed (``<study>/seed<s>``'s
    ``latest.pt``: a study fine-tuned seed by seed), else ``checkpoint_of(init_from)`` for every learner.

    Existence is not checked; raises ``ValueError`` with one sentence when ``init_from`` names a study
    and the new run is no study, or a study of a seed it has no learner of.
    """
    source = Path(init_from)
    if not is_study(source):
        return [checkpoint_of(source)] * (len(seeds) if seeds else 1)
    record = yaml.safe_load((source / STUDY_FILE).read_text())
    own = [int(seed) for seed in record["seeds"]]
    if not seeds:
        example = source / learner_folder(own[0])
        raise ValueError(
            f"init_from={init_from} is a study: start a study from it with seeds among its own ({own}), each "
            f"learner from the learner of its seed, or name one learner, e.g. init_from={example}."
        )
    missing = [seed for seed in seeds if seed not in own]
    if missing:
        raise ValueError(
            f"init_from={init_from} holds no learner of seed {missing[0]}: a study started from a study takes "
            f"each learner from the learner of its seed, so give seeds among {own}."
        )
    return [checkpoint_of(source / learner_folder(seed)) for seed in seeds]


def study_learners(folder: str | Path) -> list[Path] | None:
    """The learners' run directories of the study at ``folder`` that exist, in its seeds' order;
    ``None`` when ``folder`` is no study directory (no ``study.yaml``), ``[]`` when its record is unreadable."""
    if not is_study(folder):
        return None
    try:
        dirs = learner_dirs(folder)
    except (yaml.YAMLError, KeyError, TypeError):
        return []
    return [d for d in dirs if d.is_dir()]


def run_state(run: str | Path) -> str:
    """``"finished"``, or why not: the one definition of a finished run.

    A run is finished when its ``latest.pt`` says so (the checkpoint written when the loop ended,
    at C_max or once ``max_minutes`` was spent); a checkpoint written before that record counts as
    finished when it reached ``total_steps``.
    """
    from etsac.checkpoint import CheckpointError, read_checkpoint

    latest = checkpoint_of(Path(run), DEFAULT_WHICH)
    if not latest.is_file():
        return f"no {CHECKPOINTS}/{LATEST} yet"
    try:
        saved = read_checkpoint(latest, require=("counters",))
    except CheckpointError as err:
        return str(err).rstrip(".")
    step, total = saved["counters"]["step"], saved.get("config", {}).get("total_steps", 0)
    finished = saved.get("workspace", {}).get("finished")
    if finished is None:  # written before checkpoints recorded it
        finished = step >= total
    return "finished" if finished else f"still training or stopped at C = {step:,} of {total:,}"


def finished(run: str | Path) -> bool:
    """Whether the run's loop ended (``run_state`` is ``"finished"``)."""
    return run_state(run) == "finished"


def read_study_checkpoint(study: str | Path, device="cpu") -> dict:
    """The study checkpoint of ``study`` (``{"format", "seeds", "learners": [checkpoint, ...]}``),
    through the one checkpoint reader; raises ``CheckpointError`` with one sentence."""
    from etsac.checkpoint import CheckpointError, read_checkpoint

    path = study_checkpoint(study)
    if not path.is_file():
        raise CheckpointError(
            f"no study checkpoint at {path}; resume needs a study directory written by etsac.train seeds=[...]."
        )
    return read_checkpoint(path, device, require=("seeds", "learners"), format=STUDY_FORMAT)
