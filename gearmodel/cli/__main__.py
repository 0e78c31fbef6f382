"""``python -m gearmodel.cli``, as the module cli.py ran before it became a package (the
documented spelling is ``python -m gearmodel``)."""

import sys

from . import main

sys.exit(main())
