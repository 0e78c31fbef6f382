"""The command line ``gearmodel`` (``python -m gearmodel``; ``gearmodel --help`` lists the
commands).

- :mod:`.parser`: the argument parser (:func:`build_parser`, its ``--help`` texts and its
  one-line errors with a "did you mean" hint)
- :mod:`.commands`: one function per command and :data:`~.commands.COMMANDS`, the table
  the dispatcher reads
- :mod:`.outputs`: the output path, the title of what differs from the paper, the files
- :mod:`.memory`: the memory check before a sweep starts
- :mod:`.run`: :func:`main`, the dispatcher and its exit statuses (2 bad input, 130 Ctrl-C)

The figures of the sweeps are drawn by :mod:`gearmodel.viz.sweeps`.
"""

from .parser import build_parser
from .run import main

__all__ = ["build_parser", "main"]
