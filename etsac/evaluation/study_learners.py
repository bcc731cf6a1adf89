"""Where a study's learners live: the one place evaluation and plotting look them up.

A study (``python -m etsac.train seeds=[...]``) writes ``study.yaml`` into its directory, whose
``learners`` names each learner's run directory (``seed<s>/``, a run directory as a single run
writes it). ``study_learners`` reads it; everything that takes a run directory and meets a study
(``evaluate run=``, ``evaluate sweep=``, ``plot curves``, ``plot trajectory run=``) goes through it.
"""

from __future__ import annotations

from pathlib import Path

import yaml

STUDY_FILE = "study.yaml"


def study_learners(folder: str | Path) -> list[Path] | None:
    """The learners' run directories of the study at ``folder``, in its seeds' order; ``None`` when
    ``folder`` is no study directory (no study.yaml). Learners listed but absent are left out."""
    path = Path(folder) / STUDY_FILE
    if not path.is_file():
        return None
    try:
        study = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError:
        return []
    names = study.get("learners") or [] if isinstance(study, dict) else []
    return [Path(folder) / str(name) for name in names if (Path(folder) / str(name)).is_dir()]
