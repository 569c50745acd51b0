"""``python -m conformance.gen``: write the fixtures (see the package docstring)."""

import sys

from .driver import main

sys.exit(main())
