# `pre-commit install` once; then every commit runs the same checks as CI, with the ruff and
# import-linter that `pip install -e ".[dev]"` pinned (local hooks: nothing is downloaded).
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: ruff check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: ruff-format
        name: ruff format
        entry: ruff format --force-exclude --check
        language: system
        types_or: [python, pyi]
