"""``python -m nblib``: see :mod:`nblib.cli` (``python -m nblib --help``)."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
