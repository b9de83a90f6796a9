"""``python -m fcsdesign.cli``: the same as the ``fcsdesign`` command."""

import sys

from fcsdesign.cli import main

sys.exit(main())
