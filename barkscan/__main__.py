"""``python -m barkscan``: the same as the ``barkscan`` command."""

import sys

from barkscan.cli import main

sys.exit(main())
