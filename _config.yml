title: "gearmodel: a reproduction of a braiding-machine gear model"
author: gearmodel developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, notebooks, "**.ipynb_checkpoints", "*.src.ipynb", .cache]

# the works cited with {cite}: the path is relative to the folder jupyter-book builds, book/
# (tools/build_book.py: jupyter-book build book --config _config.yml), so it names the
# repository's references.bib
bibtex_bibfiles: ["../references.bib"]

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist]

html:
  use_search_button: true
  use_repository_button: false
  home_page_in_navbar: true

sphinx:
  config:
    # Jupyter Book's default extensions without sphinx_thebe: an offline static book has
    # no kernel to launch, and sphinx-thebe's inline config script ends up twice in every
    # <head> under Sphinx 7.4 (asset de-duplication sees (None, body) and ("", body) as
    # different), the second copy failing with "Identifier 'THEBE_JS_URL' has already
    # been declared"; tests/browser allow no console error
    extensions: [sphinx_togglebutton, sphinx_copybutton, myst_nb, jupyter_book,
                 sphinx_comments, sphinx_external_toc, sphinx.ext.intersphinx, sphinx_design,
                 sphinx_book_theme, sphinxcontrib.bibtex]
    # citations read as "Kahraman and Singh [1990]"; the list on book/references.md
    bibtex_reference_style: author_year
    # long code and output lines wrap instead of running off the page (book/_assets)
    html_css_files: ["wrap.css"]
    html_show_copyright: false
    mathjax_path: "mathjax/tex-chtml.js"
    html_static_path: ["_assets"]
    suppress_warnings: ["mystnb.unknown_mime_type"]
    numfig: true
    # without a default the theme's light/dark switch logs "invalid theme mode"
    html_context:
      default_mode: auto
    # Markdown outputs (figure captions, tables) are parsed as MyST: their maths renders
    nb_render_markdown_format: myst
