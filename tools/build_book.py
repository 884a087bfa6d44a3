#!/usr/bin/env python
"""Build the static book of the collection (``make book``) and print chapters to PDF.

Usage::

    python tools/build_book.py [--out site]                    # student edition (make book)
    python tools/build_book.py --edition instructor [--out site-instructor]
    python tools/build_book.py --pdf 05 [07 ...] [--out handouts] [--site site]

Editions.  The **student** edition (the default, the one to publish) renders
nbtool's student conversion of every chapter: no model solutions, no hidden
tests, no model written answers; answer cells read ``pass  # YOUR CODE HERE``
(``YOUR ANSWER HERE``) and every output from the Exercises heading on is
cleared, as a student sees a fresh copy.  The **instructor** edition renders
the teacher copies with everything.  The title, the landing page and every
page's footer say which edition it is.

Steps: stage the notebooks with a generated landing page (the table of
contents in reading order) in a temporary folder; rewrite the links between
notebooks from JupyterLab's heading anchors (``#Item-6:-the-indices``) to the
book's (``#item-6-the-indices``); give every picture alt text derived from its
cell (an ``alt`` carried in the output's metadata, else the figure's titles
and axis labels in the cell's source, else the sentence that introduces it);
copy MathJax 3 from the npm tarball that ``make book`` keeps in the virtual
environment, and book/static (phone, equation and print rules; the sidebar
buttons' fix for pydata-sphinx-theme#2451) into the site's static files; run
Sphinx with ``book/conf.py``.  Stored outputs are rendered as they are;
nothing is executed and no page loads anything from the network.

``--out`` is never a user's folder: it must be new, empty or an earlier
output of this tool, never the sources, a file or a link (``nblib/_outdir.py``);
the site is built beside it and swapped in, so an interrupted build loses
nothing.

Printing (handouts): ``--pdf NN`` builds the book (or uses ``--site DIR``, an
earlier build) and prints chapter NN with Debian's Chromium
(``chromium --headless --print-to-pdf``, A4, no header or footer lines) into
``--out`` (default ``handouts/``) as ``NN-name.pdf``.  The print stylesheet
(book/static/nblib-book.css, ``@media print``) drops the sidebars and the
header and wraps code lines instead of cutting them at the margin.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import nbtool  # noqa: E402  (the collection and its titles, in reading order; the student conversion)

from nblib import _outdir  # noqa: E402  (safe output folders)

EDITIONS = ("student", "instructor")
DEFAULT_OUT = {"student": ROOT / "site", "instructor": ROOT / "site-instructor"}
TOOL = "build_book"
CHROMIUM = os.environ.get("NBLIB_CHROMIUM", "/usr/bin/chromium")

MATHJAX_VERSION = "3.2.2"
MATHJAX_TARBALL = (
    Path(sys.prefix) / "share" / "nblib-book" / f"mathjax-{MATHJAX_VERSION}.tgz"
)
GROUPS = [  # (caption, first notebook number of the group)
    ("Start here", 0),
    ("Curves first", 5),
    ("The surface of the paper", 8),
    ("Beyond the paper", 11),
    ("The paper, read closely", 16),
]
TARGET_RE = re.compile(r"^(?P<target>[0-9][0-9]-[a-z0-9-]+\.ipynb)?#(?P<anchor>\S+)$")


def book_anchor(anchor):
    """The book's anchor for a JupyterLab heading anchor (spaces already '-')."""
    return re.sub(r"[^\w\-]", "", anchor.lower())


def rewrite_links(source):
    """Rewrite ``[text](NN-name.ipynb#Anchor)`` and ``[text](#Anchor)``; balanced parentheses allowed."""
    out, pos = [], 0
    for match in re.finditer(r"\]\(", source):
        if match.start() < pos:
            continue
        depth, k = 1, match.end()
        while depth and k < len(source):
            depth += {"(": 1, ")": -1}.get(source[k], 0)
            k += 1
        target = TARGET_RE.match(source[match.end() : k - 1])
        if target:
            out.append(source[pos : match.end()])
            out.append(
                f"{target.group('target') or ''}#{book_anchor(target.group('anchor'))})"
            )
            pos = k
    return "".join(out) + source[pos:]


OUTPUT_LINK_RE = re.compile(
    r"(?P<stem>\b[0-9][0-9]-[a-z0-9-]+)\.ipynb(?:#(?P<anchor>[^)\s\"']+))?"
)


def rewrite_output_links(text):
    """In rendered outputs links are not resolved by Sphinx: point them at the pages directly."""
    return OUTPUT_LINK_RE.sub(
        lambda m: (
            f"{m.group('stem')}.html"
            + (f"#{book_anchor(m.group('anchor'))}" if m.group("anchor") else "")
        ),
        text,
    )


EDITION_TEXT = {
    "student": [
        "**Student edition.** The exercises appear as in your own copy: answer cells to fill in,",
        "self-checks to run, no solutions. Work them in JupyterLab (`make lab`).",
    ],
    "instructor": [
        "**Instructor edition.** This edition prints the model solutions, the hidden tests and the",
        "model written answers. Do not publish it to students; `make book` builds the student edition.",
    ],
}


def landing_page(paths, edition="student"):
    lines = [
        "# nblib: neutrosophic B-spline surfaces",
        "",
        *EDITION_TEXT[edition],
        "",
        "A Jupyter teaching collection on neutrosophic B-spline surface approximation (NB-sSA):",
        "three membership surfaces (truth, indeterminacy, falsity) over one control net.",
        "This book shows every chapter with its stored outputs; the interactive views appear as",
        "still images — open the notebooks in JupyterLab to turn and change them.",
        "",
        f"Start with [the index and concordance]({paths[0].stem}.ipynb).",
        "",
    ]
    numbers = [int(p.name[:2]) for p in paths]
    for k, (caption, first) in enumerate(GROUPS):
        last = GROUPS[k + 1][1] if k + 1 < len(GROUPS) else 100
        members = [p for p, n in zip(paths, numbers) if first <= n < last]
        if members:
            lines += ["```{toctree}", ":maxdepth: 1", f":caption: {caption}", ""]
            lines += [p.stem for p in members] + ["```", ""]
    return "\n".join(lines)


ALT_MAX = 300
TITLE_RE = re.compile(
    r"""(?:set_title|suptitle|\btitle)\s*[=(]\s*[rf]?(["'])(?P<text>.+?)\1"""
)
LABEL_RE = re.compile(
    r"""(?:set_xlabel|set_ylabel|set_zlabel|\bxlabel|\bylabel)\s*[=(]\s*[rf]?(["'])(?P<text>.+?)\1"""
)
CALL_RE = re.compile(
    r"\b(?P<name>paper_figure|plot_\w+|\w+_explorer|\w+_editor)\(\s*(?P<arg>\d+)?"
)


def _plain(text):
    """Markdown/TeX/f-string residue out of a short text for a screen reader."""
    text = re.sub(r"\{[^{}]*\}", "…", text) if "{" in text and "$" not in text else text
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links: their text
    text = re.sub(
        r"\\(?:text|mathrm|mathbf|mathit|operatorname)\{([^{}]*)\}", r"\1", text
    )
    text = re.sub(r"\\([a-zA-Z]+)", r"\1", text).replace("{", "").replace("}", "")
    text = re.sub(r"[*_`#>$\\]", "", text)
    return re.sub(r"\s+", " ", text).strip()


def _first_sentence(markdown, enough=60):
    """The opening sentence of the first paragraph (two if the first is a short lead-in such as 'Here it is:')."""
    for block in re.split(r"\n\s*\n", markdown):
        block = block.strip()
        if block and not block.startswith(("#", "|", "```", "<", "$$", "---", "[")):
            sentences = re.split(r"(?<=[.!?:])\s", _plain(block))
            text = sentences[0]
            for more in sentences[1:]:
                if len(text) >= enough and not text.endswith(":"):
                    break
                text += " " + more
            return text
    return ""


def image_alt(cell, heading="", before=""):
    """Alt text for the pictures of one code cell: what the picture shows, in words.

    In order: an ``alt`` carried in the first picture's output metadata (for
    ``image/png`` or at the top level); else the titles and axis labels set in
    the cell's source (``set_title``, ``title=``, ``set_xlabel`` ...) or the
    library function that draws it (``paper_figure(4`` is "Figure 4 of the
    paper"); then the section's heading and the first sentence of the
    markdown cell before it.  Never empty; at most 300 characters.

    >>> import nbformat
    >>> cell = nbformat.v4.new_code_cell('ax.set_title("GCV score of the fit"); ax.set_xlabel("lambda")')
    >>> cell.outputs = [nbformat.v4.new_output("display_data", {"image/png": "iVBOR", "text/plain": "<Figure>"})]
    >>> image_alt(cell, "5. Smoothing", "The score falls, then rises.")
    'Figure: GCV score of the fit (axes: lambda). In section “5. Smoothing”. The score falls, then rises.'
    """
    kind = "Figure"
    for output in cell.get("outputs", []):
        data, meta = output.get("data", {}), output.get("metadata", {})
        if "application/vnd.jupyter.widget-view+json" in data:
            kind = "Still picture of the interactive view"
        for candidate in (
            meta.get("image/png", {}).get("alt")
            if isinstance(meta.get("image/png"), dict)
            else None,
            meta.get("alt"),
        ):
            if isinstance(candidate, str) and candidate.strip():
                return _plain(candidate)[:ALT_MAX]
    source = cell.source
    titles = list(
        dict.fromkeys(_plain(m.group("text")) for m in TITLE_RE.finditer(source))
    )
    labels = list(
        dict.fromkeys(_plain(m.group("text")) for m in LABEL_RE.finditer(source))
    )
    calls = []
    for m in CALL_RE.finditer(source):
        if m.group("name") == "paper_figure" and m.group("arg"):
            calls.append(f"Figure {m.group('arg')} of the paper")
        elif m.group("name") != "paper_figure":
            calls.append(m.group("name").replace("_", " "))
    calls = list(dict.fromkeys(calls))
    titles = [
        t for t in titles if len(re.sub(r"[^A-Za-z]", "", t)) >= 3
    ]  # not an f-string's bare placeholders
    what = "; ".join(titles) or "; ".join(calls)
    text = (
        what
        if what.startswith("Figure") and kind == "Figure"
        else f"{kind}: {what}"
        if what
        else kind
    )
    if labels:
        text += f" (axes: {', '.join(label for label in labels if label)})"
    text += "."
    if heading:
        text += f" In section “{_plain(heading)}”."
    sentence = _first_sentence(before)
    if sentence:
        text += f" {sentence}"
    text = text.replace("..", ".").strip()
    return text if len(text) <= ALT_MAX else text[: ALT_MAX - 1].rstrip() + "…"


def add_alt_texts(nb):
    """Set ``mystnb.image.alt`` on every code cell with a picture (myst-nb writes it on the img)."""
    heading, before = "", ""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if re.match(r"#{1,4} ", line):
                    heading = line.lstrip("#").strip()
            before = cell.source
            continue
        if cell.cell_type != "code":
            continue
        if any(
            k.startswith("image/")
            for o in cell.get("outputs", [])
            for k in o.get("data", {})
        ):
            image = cell.metadata.setdefault("mystnb", {}).setdefault("image", {})
            image.setdefault("alt", image_alt(cell, heading, before))
    return nb


def stage(src, edition="student"):
    """Write the book's sources into the empty folder ``src``; return the notebooks' paths (reading order)."""
    if edition not in EDITIONS:
        raise ValueError(f"edition = {edition!r}; expected one of {EDITIONS}")
    src = Path(src)
    (src / "_static").mkdir(parents=True, exist_ok=True)
    paths = nbtool.collection()
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        if edition == "student":
            nb = nbtool.student_copy(nb, keep_outputs=True)
        for cell in nb.cells:
            if cell.cell_type == "markdown":
                cell.source = rewrite_links(cell.source)
            for output in cell.get(
                "outputs", []
            ):  # a table printed as Markdown/HTML links pages too
                data = output.get("data", {})
                for mime in ("text/markdown", "text/html"):
                    if mime in data:
                        text = (
                            data[mime]
                            if isinstance(data[mime], str)
                            else "".join(data[mime])
                        )
                        data[mime] = rewrite_output_links(text)
        add_alt_texts(nb)
        nbformat.write(nb, src / path.name)
    for extra in nbtool.NOTEBOOKS.iterdir():  # data files the notebooks read or show
        if extra.is_file() and extra.suffix != ".ipynb":
            shutil.copy2(extra, src / extra.name)
    (src / "index.md").write_text(landing_page(paths, edition), encoding="utf-8")
    shutil.copy2(ROOT / "book" / "conf.py", src / "conf.py")
    for static in (ROOT / "book" / "static").iterdir():
        shutil.copy2(static, src / "_static" / static.name)
    if not MATHJAX_TARBALL.exists():
        raise FileNotFoundError(
            f"{MATHJAX_TARBALL} is missing; `make book` fetches it "
            f"(npm pack mathjax@{MATHJAX_VERSION})"
        )
    with tarfile.open(MATHJAX_TARBALL) as tar:
        members = [
            m
            for m in tar.getmembers()
            if m.name.startswith("package/es5/") and m.isfile()
        ]
        for m in members:
            m.name = m.name[len("package/es5/") :]
        tar.extractall(src / "_static" / "mathjax", members=members, filter="data")
    return paths


def render(dest, edition="student"):
    """Stage and run Sphinx; the site's files go into the empty folder ``dest``."""
    with tempfile.TemporaryDirectory(prefix="nblib-book-") as work:
        src, html = (
            Path(work) / "src",
            Path(work) / "html",
        )  # myst-nb writes beside html/: keep that in work/
        paths = stage(src, edition)
        cmd = [
            sys.executable,
            "-m",
            "sphinx",
            "-b",
            "html",
            "-q",
            "-j",
            "auto",
            "-d",  # Sphinx's cache beside html/, in work/ (gone with it), not in the site
            str(Path(work) / "doctrees"),
            str(src),
            str(html),
        ]
        subprocess.run(
            cmd, check=True, env={**os.environ, "NBLIB_BOOK_EDITION": edition}
        )
        for entry in html.iterdir():
            shutil.move(str(entry), str(Path(dest) / entry.name))
    return paths


def _shown(path):
    return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path


def build(out=None, edition="student"):
    """Build the ``edition`` of the book into ``out`` (default site/, site-instructor/); return its Path."""
    if edition not in EDITIONS:
        raise ValueError(
            f"--edition {edition!r}; expected one of {', '.join(EDITIONS)}"
        )
    out = DEFAULT_OUT[edition] if out is None else out
    count = []
    out = _outdir.replace_dir(out, TOOL, lambda tmp: count.extend(render(tmp, edition)))
    print(
        f"book ({edition} edition): {len(count)} chapters -> {_shown(out)}/index.html"
    )
    return out


def chapter_page(site, number):
    """The built page of chapter ``number`` ('05' or 5) in ``site``; ValueError if there is none."""
    text = str(number)
    if not re.fullmatch(r"\d{1,2}", text):
        raise ValueError(f"--pdf {text!r}; expected a chapter number such as 05")
    pages = sorted(Path(site).glob(f"{int(text):02d}-*.html"))
    if not pages:
        raise ValueError(f"--pdf {text!r}: no chapter {int(text):02d} in {site}")
    return pages[0]


def print_page(page, pdf, timeout=180):
    """Print one built page to ``pdf`` with headless Chromium (A4, print stylesheet, MathJax typeset)."""
    if not Path(CHROMIUM).exists():
        raise FileNotFoundError(
            f"{CHROMIUM} not found: apt-get install -y --no-install-recommends chromium "
            f"(or set NBLIB_CHROMIUM)"
        )
    with tempfile.TemporaryDirectory(prefix="nblib-print-") as profile:
        cmd = [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            f"--user-data-dir={profile}",
            "--no-pdf-header-footer",
            "--run-all-compositor-stages-before-draw",
            "--virtual-time-budget=30000",
            f"--print-to-pdf={pdf}",
            Path(page).resolve().as_uri(),
        ]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0 or not Path(pdf).exists():
        raise RuntimeError(
            f"chromium could not print {page}: {proc.stderr.strip()[-300:]}"
        )
    return Path(pdf)


def print_chapters(numbers, out="handouts", site=None, edition="student"):
    """Print chapters to ``out/NN-name.pdf`` (``out`` replaced as a whole); return the PDFs' paths."""

    def fill(tmp):
        with tempfile.TemporaryDirectory(prefix="nblib-book-pdf-") as work:
            built = Path(site) if site is not None else Path(work)
            if site is None:
                render(built, edition)
            pages = [chapter_page(built, n) for n in numbers]
            for page in pages:
                print_page(page, Path(tmp) / f"{page.stem}.pdf")
                written.append(page.stem + ".pdf")

    for n in numbers:  # a bad number is refused before the build
        if not re.fullmatch(r"\d{1,2}", str(n)):
            raise ValueError(f"--pdf {str(n)!r}; expected a chapter number such as 05")
    if site is not None and not (Path(site) / "index.html").is_file():
        raise ValueError(
            f"--site {str(site)!r} is not a built book (no index.html); run make book first"
        )
    written = []
    out = _outdir.replace_dir(out, TOOL + " pdf", fill)
    for name in written:
        print(f"{_shown(out / name)}")
    return [out / name for name in written]


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--edition",
        choices=EDITIONS,
        default="student",
        help="student (no solutions; the default, make book) or instructor (with solutions)",
    )
    parser.add_argument(
        "--out",
        default=None,
        help="new, empty or earlier output folder of this tool (replaced), never the sources; "
        "default site/ (student), site-instructor/ (instructor), handouts/ (--pdf)",
    )
    parser.add_argument(
        "--pdf", nargs="+", metavar="NN", help="print these chapters to PDF (handouts)"
    )
    parser.add_argument(
        "--site",
        default=None,
        help="with --pdf: print from this built book instead of building",
    )
    args = parser.parse_args(argv)
    try:
        if args.pdf:
            print_chapters(
                args.pdf,
                ROOT / "handouts" if args.out is None else args.out,
                args.site,
                args.edition,
            )
        else:
            if args.site:
                raise ValueError("--site is only used with --pdf")
            build(args.out, args.edition)
    except (
        ValueError,
        FileNotFoundError,
        RuntimeError,
    ) as exc:  # OutDirError is a ValueError
        parser.exit(2, f"build_book: error: {exc}\n")
    except subprocess.CalledProcessError as exc:
        parser.exit(
            1,
            f"build_book: error: sphinx failed (exit status {exc.returncode}); nothing was replaced\n",
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
