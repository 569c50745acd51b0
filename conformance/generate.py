#!/usr/bin/env python3
"""Entry point kept for ``python conformance/generate.py [--out DIR] [--quiet]``: runs the
generator package ``conformance/gen`` (its docstring says how the fixtures are made). Not
part of the provenance hash; it only calls ``gen.driver.main``."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

if __name__ == "__main__":
    from gen.kernels import pin_process  # noqa: E402

    pin_process([str(Path(__file__).resolve())] + sys.argv[1:])
    from gen.driver import main  # noqa: E402

    sys.exit(main())
