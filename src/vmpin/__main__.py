"""``python -m vmpin``."""

import sys

from .cli import main

sys.exit(main())
