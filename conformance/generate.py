#!/usr/bin/env python3
"""Entry point kept for ``python conformance/generate.py [--out DIR] [--quiet]``: runs the
generator package ``conformance/gen`` (its docstring says how the fixtures are made). Not
part of the provenance hash; it only calls ``gen.driver.main``."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from gen.driver import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
