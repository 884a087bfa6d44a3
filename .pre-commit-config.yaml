# pre-commit hooks for contributors: `pip install pre-commit && pre-commit install`
# (once per clone). The hooks run the ruff of the project's .venv (`make lint` or
# `make venv` creates it), so the version is the one pinned in requirements-lint.txt
# and the settings are those of pyproject.toml; nothing is downloaded.
# `make lint` runs the same checks on the whole tree (and mypy), as CI does.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check (lint, fixes what it safely can)
        entry: .venv/bin/ruff check --fix --force-exclude
        language: system
        types_or: [python, pyi, jupyter]
        require_serial: true
      - id: ruff-format
        name: ruff format
        entry: .venv/bin/ruff format --force-exclude
        language: system
        types_or: [python, pyi, jupyter]
        require_serial: true
