"""``python -m conformance.gen``: write the fixtures (see the package docstring)."""

import sys

from .kernels import pin_process

pin_process(["-m", "conformance.gen"] + sys.argv[1:])

from .driver import main  # noqa: E402 - after the pin: numpy loads with its settings

sys.exit(main())
