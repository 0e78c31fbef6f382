"""Rerunning one chapter of the book with other parameters: the chapters' parameters
(read from their ``parameters`` cells), strict checks of the values a user passes, the
notes a chapter shows where a value differs from the one the paper's figure or claim
uses, and the convert (jupytext) -> execute (papermill) -> render (jupyter-book) steps,
shared with ``tools/build_book.py``.

    gearmodel chapter 02 -p k_w 0.3 --quick --html -o out/

A chapter calls :func:`check` in its first code cell; a wrong name or value then stops
the run there with one line naming the parameter (and the known ones), not a traceback.

The package holds three parts: the chapters of the toc and the order of a build
(:mod:`.toc`), the parameters and their checks (:mod:`.params`), and running a chapter
(:mod:`.runner`); every name is re-exported here.
"""

from .toc import (ROOT_VARIABLE, BUILD_FIRST, BUILD_AFTER, BUILD_LAST, repository,
                  toc_files, toc_root, _toc, root, names, build_order, resolve, source)  # noqa: F401
from .params import (_RANGES, _INT_OR_NONE, ParameterError, Parameter, _parameters_cell,
                     parameters, parse, _parse_one, _kind, _unknown_message, _PARAM_TYPES,
                     _user_names, _check_value, Run, _show, check)  # noqa: F401
from .runner import (convert, build_key, up_to_date, execute, hide_injected_parameters,
                     jupyter_book, PAGE_ALONE_WARNINGS, page_config, render_html, run,
                     failure)  # noqa: F401
