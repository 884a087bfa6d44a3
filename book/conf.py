"""Sphinx configuration of the static book (``make book``; see tools/build_book.py).

The notebooks are rendered with their stored outputs (no execution), MathJax
is served from the site itself, and nothing is fetched from the network when
a page is read.

Two editions (``NBLIB_BOOK_EDITION``, set by build_book.py): ``student``
(the default, ``make book``: the student copies, no solutions) and
``instructor`` (model solutions and hidden tests).  The title, the landing
page and every page's footer name the edition.
"""

import os

EDITION = os.environ.get("NBLIB_BOOK_EDITION", "student")
if EDITION not in ("student", "instructor"):
    raise ValueError(
        f"NBLIB_BOOK_EDITION = {EDITION!r}; expected 'student' or 'instructor'"
    )
EDITION_NOTE = {
    "student": "Student edition: the exercises as you receive them, without solutions.",
    "instructor": "Instructor edition: contains the model solutions and hidden tests. Do not publish to students.",
}[EDITION]
project = "nblib: neutrosophic B-spline surfaces"
author = "nblib developers"
copyright = "2026, nblib developers"

extensions = ["myst_nb"]
root_doc = "index"
exclude_patterns = ["_build", "**.ipynb_checkpoints"]

nb_execution_mode = "off"  # stored outputs, as committed
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3  # '#heading-text' links, see build_book.jupyter_anchor
nb_ipywidgets_js = {}  # no CDN scripts for widgets ...
nb_mime_priority_overrides = [  # ... whose live view needs a kernel: show the stored image
    ("html", "application/vnd.jupyter.widget-view+json", None),
]
suppress_warnings = ["mystnb.unknown_mime_type", "myst.header"]

html_theme = "sphinx_book_theme"
html_title = "nblib: neutrosophic B-spline surfaces" + (
    " (instructor edition)" if EDITION == "instructor" else ""
)
html_static_path = ["_static"]
html_css_files = [
    "nblib-book.css"
]  # book/static: phone, equations, print (build_book.py copies it)
html_js_files = [
    "nblib-book.js"
]  # book/static: sidebar buttons on phones, full-size pictures
mathjax_path = "mathjax/tex-mml-chtml.js"  # copied into _static by build_book.py
html_theme_options = {
    "show_navbar_depth": 1,
    "use_download_button": False,
    "use_fullscreen_button": False,
    "home_page_in_toc": True,
    "show_toc_level": 2,
    "extra_footer": f'<p class="nblib-edition">{EDITION_NOTE}</p>'
    '<p class="nblib-licence">Code: BSD 3-Clause licence. Text and figures: Creative Commons '
    "Attribution 4.0 International (CC BY 4.0).</p>",
}
html_last_updated_fmt = None
html_show_sourcelink = False
html_copy_source = False  # the notebooks are in the repository; 14 MB less
html_context = {
    "default_mode": "light"
}  # the theme's mode switch starts from a known state
