#!/usr/bin/env bash
# Apply ruff's safe fixes and its formatting to the whole tree -- the library, tests,
# tools, benchmarks and the notebooks' code cells (88 columns; settings in
# pyproject.toml) -- then list what still needs a hand before `make lint` passes.
#
#   tools/lint_fix.sh            refuses to run over uncommitted changes
#   FORCE=1 tools/lint_fix.sh    runs anyway (the result is then mixed with them)
#
# Only the sources of code cells change: stored outputs, metadata and markdown are
# left as they are, so nothing needs re-executing. Review with `git diff`, run the
# tests, commit. Needs the .venv's ruff (`make lint` installs it) or RUFF=path.
set -euo pipefail
cd "$(dirname "$0")/.."
RUFF=${RUFF:-.venv/bin/ruff}
if [ ! -x "$RUFF" ]; then
    echo "lint_fix: no $RUFF; run 'make lint' once (it installs ruff into .venv) or set RUFF=" >&2
    exit 2
fi
if [ "${FORCE:-0}" != 1 ] && [ -n "$(git status --porcelain --untracked-files=no)" ]; then
    echo "lint_fix: uncommitted changes in the tree; commit them first (or FORCE=1)" >&2
    git status --short --untracked-files=no >&2
    exit 2
fi
"$RUFF" --version
"$RUFF" check --fix-only --quiet .   # safe fixes only: import order, pyupgrade, whitespace (F401 is left to review)
"$RUFF" format .
echo
echo "What is left for a hand (ruff check --statistics; 'ruff check .' shows where):"
if "$RUFF" check --statistics .; then
    echo "nothing: ruff check passes"
fi
git diff --shortstat
