"""The static book (``make book``) read in headless Chromium with no network.

The site is built from the committed notebooks into a temporary folder and
served on 127.0.0.1; every request for another host is aborted and recorded.
Each page of the book must then

* load with no console error, page error or request to another host;
* have its mathematics typeset by the MathJax served from the site itself
  (``mjx-container`` elements present, no raw ``$...$`` left in the text);
* show every image (decoded, non-zero width);

and every link inside the site must name an existing page and, when it has a
``#fragment``, an existing element id on that page.

The book is the student edition (``make book``): no model solution, hidden
test or model written answer of the teacher copies appears in any page, and
every page says which edition it is.  Every picture has alt text that is not
a file name.  On a phone (390 x 844) both sidebar buttons open their sidebar
(pydata/pydata-sphinx-theme#2451, fixed in book/static/nblib-book.js), long
display equations and code scroll inside their box and no page is wider than
the screen.  A chapter prints to PDF (``build_book.py --pdf``) with the print
stylesheet: no sidebars, code wrapped, the chapter's title in the file.
"""

from __future__ import annotations

import html.parser
import re
import shutil
import subprocess
import threading
from functools import partial
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlsplit

import pytest
from conftest import load_tool
from e2e_harness import CHROMIUM, CHROMIUM_ARGS, REPO, check_tools

pytestmark = pytest.mark.browser


def _load_builder():
    return load_tool("build_book")


class _Quiet(SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class _Anchors(html.parser.HTMLParser):
    """Element ids and link targets of one HTML page."""

    def __init__(self):
        super().__init__()
        self.ids, self.links = set(), []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    check_tools()
    builder = _load_builder()
    if not builder.MATHJAX_TARBALL.exists():
        pytest.fail(
            f"{builder.MATHJAX_TARBALL} missing: run `make book` (or `make venv-test`) first",
            pytrace=False,
        )
    out = builder.build(tmp_path_factory.mktemp("book") / "site")
    server = ThreadingHTTPServer(("127.0.0.1", 0), partial(_Quiet, directory=str(out)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield out, f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


def _pages(out):
    chapters = sorted(p.name for p in out.glob("[0-9][0-9]-*.html"))
    return ["index.html", *chapters, "search.html"]


def test_book_has_every_chapter_in_reading_order(site):
    out, _ = site
    notebooks = sorted(p.stem for p in (REPO / "notebooks").glob("[0-9][0-9]-*.ipynb"))
    assert [Path(p).stem for p in _pages(out)[1:-1]] == notebooks
    index = (out / "index.html").read_text(encoding="utf-8")
    positions = [index.find(f'href="{name}.html"') for name in notebooks]
    assert all(p >= 0 for p in positions) and positions == sorted(positions), (
        "table of contents out of order"
    )


def test_links_inside_the_site_resolve(site):
    out, _ = site
    parsed = {}
    for path in out.rglob("*.html"):
        if "_static" in path.parts:
            continue
        parser = _Anchors()
        parser.feed(path.read_text(encoding="utf-8"))
        parsed[path.resolve()] = parser
    broken = []
    for path, parser in parsed.items():
        for href in parser.links:
            if urlsplit(href).scheme or href.startswith(("mailto:", "//")):
                continue
            target, fragment = urldefrag(href)
            page = (path.parent / unquote(target)).resolve() if target else path
            if page.is_dir():
                page = page / "index.html"
            if not page.exists():
                broken.append(f"{path.name}: {href} (no such file)")
            elif fragment and page.suffix == ".html":
                ids = parsed[page].ids if page in parsed else set()
                if unquote(fragment) not in ids:
                    broken.append(f"{path.name}: {href} (no element #{fragment})")
    assert broken == []


RAW_MATH = re.compile(r"(?<![\w\\])\$[^$\s][^$\n]{0,200}?[^$\s\\]\$(?!\w)|\\\(|\\\[")


def test_every_page_renders_offline(site):
    """Load each page with all outside requests aborted: math typeset, images shown, no errors."""
    check_tools()
    from playwright.sync_api import sync_playwright

    out, base = site
    problems = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(
            executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True
        )
        try:
            context = browser.new_context()
            outside = []

            def route(request_route):
                url = request_route.request.url
                if url.startswith(base):
                    request_route.continue_()
                else:
                    outside.append(url)
                    request_route.abort()

            context.route("**/*", route)
            page = context.new_page()
            errors = []
            page.on(
                "console",
                lambda m: (
                    errors.append(f"console {m.type}: {m.text}")
                    if m.type == "error"
                    else None
                ),
            )
            page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
            for name in _pages(out):
                outside.clear()
                errors.clear()
                page.goto(f"{base}/{name}", wait_until="load")
                if page.evaluate("() => document.querySelectorAll('.math').length"):
                    page.wait_for_function(
                        "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                        timeout=30_000,
                    )
                    page.evaluate("() => MathJax.startup.promise")
                state = page.evaluate("""() => {
                    const main = document.querySelector('main') || document.body;
                    const clone = main.cloneNode(true);
                    clone.querySelectorAll('pre, code, script, style, mjx-container, .MathJax')
                        .forEach(e => e.remove());
                    const imgs = [...document.images].filter(i => !i.closest('.sidebar-primary-items__start'));
                    const fileName = /\\.(png|svg|jpe?g|gif|webp)$/i;
                    const noAlt = [...document.images].filter(i => {
                        const alt = (i.getAttribute('alt') || '').trim();
                        return !alt || fileName.test(alt) || alt === i.getAttribute('src');
                    }).map(i => (i.getAttribute('src') || '').slice(0, 60));
                    return {
                        math: document.querySelectorAll('.math, div.math, span.math').length,
                        typeset: document.querySelectorAll('mjx-container').length,
                        mjxErrors: document.querySelectorAll('mjx-merror').length,
                        text: clone.innerText,
                        images: imgs.length,
                        broken: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 80)),
                        noAlt,
                    };
                }""")
                if state["math"] and not state["typeset"]:
                    problems.append(f"{name}: {state['math']} formulas, none typeset")
                if state["mjxErrors"]:
                    problems.append(f"{name}: {state['mjxErrors']} MathJax errors")
                raw = RAW_MATH.findall(state["text"])
                if raw:
                    problems.append(f"{name}: raw TeX left in the text: {raw[:3]}")
                if state["broken"]:
                    problems.append(f"{name}: images not shown: {state['broken'][:3]}")
                if state["noAlt"]:
                    problems.append(
                        f"{name}: {len(state['noAlt'])} images without alt text: {state['noAlt'][:3]}"
                    )
                if outside:
                    problems.append(
                        f"{name}: requests to other hosts: {sorted(set(outside))[:3]}"
                    )
                if errors:
                    problems.append(f"{name}: {errors[:3]}")
                if name.startswith(("0", "1")) and not state["images"]:
                    problems.append(f"{name}: a chapter with no image")
        finally:
            browser.close()
    assert not problems, "\n".join(problems)


# -- the student edition ------------------------------------------------------------------------------
class _Text(html.parser.HTMLParser):
    """The text of a page (scripts and styles left out), whitespace collapsed; and of its <pre> and <p> blocks."""

    def __init__(self):
        super().__init__()
        self.parts, self._skip, self.blocks, self._open = (
            [],
            0,
            {"pre": [], "p": []},
            [],
        )

    def handle_starttag(self, tag, attrs):
        self._skip += tag in ("script", "style")
        if tag in self.blocks:
            self._open.append((tag, len(self.parts)))

    def handle_endtag(self, tag):
        self._skip -= tag in ("script", "style") and self._skip > 0
        if self._open and self._open[-1][0] == tag:
            _, start = self._open.pop()
            self.blocks[tag].append(" ".join("".join(self.parts[start:]).split()))

    def handle_data(self, data):
        if not self._skip:
            self.parts.append(data)

    @classmethod
    def parse(cls, path):
        parser = cls()
        parser.feed(Path(path).read_text(encoding="utf-8"))
        return parser

    @classmethod
    def of(cls, path):
        return " ".join("".join(cls.parse(path).parts).split())


def _between(source, begin, end):
    lines, inside = [], False
    for line in source.splitlines():
        if line.strip() == begin:
            inside = True
        elif line.strip() == end:
            inside = False
        elif inside:
            lines.append(line)
    return lines


def _secrets(path, nbtool):
    """Lines of the model solutions, hidden tests and model written answers a student must not see.

    Only distinctive ones: at least 16 characters, and not also in the student copy itself.
    """
    import nbformat

    nb = nbformat.read(path, as_version=4)
    student = " ".join(
        " ".join(c.source.split()) for c in nbtool.student_copy(nb).cells
    )
    found = []
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("solution") and cell.cell_type == "code":
            found += [
                ("solution", line)
                for line in _between(
                    cell.source, "### BEGIN SOLUTION", "### END SOLUTION"
                )
            ]
        elif meta.get("solution") and cell.cell_type == "markdown":
            sentences = re.split(r"(?<=[.;:])\s+", " ".join(cell.source.split()))
            found += [
                ("written answer", s)
                for s in sentences
                if not re.search(r"[$\\*_`\[\]|#<>]", s)
            ]
        elif meta.get("grade") and cell.cell_type == "code":
            found += [
                ("hidden test", line)
                for line in _between(
                    cell.source, "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"
                )
            ]
    found = [(kind, " ".join(text.split())) for kind, text in found]
    return [
        (kind, text) for kind, text in found if len(text) >= 16 and text not in student
    ]


def _leaks(site_dir, nbtool):
    leaks, checked = [], 0
    for path in nbtool.collection():
        text = _Text.of(Path(site_dir) / f"{path.stem}.html")
        for kind, secret in _secrets(path, nbtool):
            checked += 1
            if secret in text:
                leaks.append(f"{path.stem}: {kind}: {secret[:70]}")
    return leaks, checked


def test_the_book_is_the_student_edition(site):
    out, _ = site
    builder = _load_builder()
    leaks, checked = _leaks(out, builder.nbtool)
    assert checked > 100, (
        "too few model lines found to compare: the test would see nothing"
    )
    assert leaks == [], "\n".join(leaks[:20])
    import nbformat

    code_stub = " ".join(builder.nbtool.CODE_STUB.split())
    for path in builder.nbtool.collection():
        nb = nbformat.read(path, as_version=4)
        answers = [
            c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution")
        ]
        page = _Text.parse(out / f"{path.stem}.html")
        code = sum(c.cell_type == "code" for c in answers)
        # answer cells as the student sees them: the stub in the code, the written answer's placeholder alone
        assert sum(code_stub in block for block in page.blocks["pre"]) == code, (
            path.stem
        )
        assert (
            page.blocks["p"].count(builder.nbtool.TEXT_STUB) == len(answers) - code
        ), path.stem
        text = " ".join("".join(page.parts).split())
        assert "Student edition" in text, (
            f"{path.stem}: the page does not say which edition it is"
        )
    landing = _Text.of(out / "index.html")
    assert "Student edition." in landing and "Instructor edition" not in landing


def test_the_instructor_edition_is_separate_and_says_so(tmp_path, monkeypatch):
    """Staged (not rendered: the student build above is the rendered one) with everything, and named."""
    import runpy

    builder = _load_builder()
    if not builder.MATHJAX_TARBALL.exists():
        pytest.fail(
            f"{builder.MATHJAX_TARBALL} missing: run `make book` first", pytrace=False
        )
    paths = builder.stage(tmp_path / "src", "instructor")
    staged = "".join(
        (tmp_path / "src" / p.name).read_text(encoding="utf-8") for p in paths
    )
    assert (
        staged.count("### BEGIN SOLUTION") > 30 and "### BEGIN HIDDEN TESTS" in staged
    )
    assert "Instructor edition" in (tmp_path / "src" / "index.md").read_text(
        encoding="utf-8"
    )
    assert builder.DEFAULT_OUT["instructor"] != builder.DEFAULT_OUT["student"]
    monkeypatch.setenv("NBLIB_BOOK_EDITION", "instructor")
    conf = runpy.run_path(str(REPO / "book" / "conf.py"))
    assert (
        "instructor edition" in conf["html_title"]
        and "Instructor edition" in conf["html_theme_options"]["extra_footer"]
    )
    # the same check that passes on the student book finds the solutions in the instructor's sources
    import html as html_lib

    import nbformat

    for p in paths:
        nb = nbformat.read(tmp_path / "src" / p.name, as_version=4)
        text = html_lib.escape("\n".join(c.source for c in nb.cells))
        (tmp_path / "src" / f"{p.stem}.html").write_text(
            f"<pre>{text}</pre>", encoding="utf-8"
        )
    leaks, _ = _leaks(tmp_path / "src", builder.nbtool)
    assert len(leaks) > 100


# -- a phone --------------------------------------------------------------------------------------------
PHONE = {
    "viewport": {"width": 390, "height": 844},
    "device_scale_factor": 2,
    "is_mobile": True,
    "has_touch": True,
}


@pytest.fixture(scope="module")
def chromium(site):
    """One headless Chromium for the phone and print tests (requests to other hosts aborted)."""
    check_tools()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(
            executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True
        )
        try:
            yield browser
        finally:
            browser.close()


def _context(browser, base, **options):
    context = browser.new_context(**options)
    context.route(
        "**/*", lambda r: r.continue_() if r.request.url.startswith(base) else r.abort()
    )
    return context


@pytest.fixture(scope="module")
def phone(site, chromium):
    _, base = site
    context = _context(chromium, base, **PHONE)
    yield context.new_page(), base
    context.close()


def test_both_sidebar_buttons_open_their_sidebar_on_a_phone(phone):
    page, base = phone
    page.goto(f"{base}/05-neutrosophic-curves.html", wait_until="load")
    for kind, dialog, link in (
        (
            "primary",
            "#pst-primary-sidebar-modal",
            'a[href="06-de-boor-and-knot-insertion.html"]',
        ),
        ("secondary", "#pst-secondary-sidebar-modal", 'a[href="#goals"]'),
    ):
        button = page.locator(f".{kind}-toggle:visible")
        assert button.count() == 1, f"{kind}: {button.count()} visible toggle buttons"
        assert not page.evaluate(f"() => document.querySelector('{dialog}').open")
        button.tap()
        page.wait_for_function(
            f"() => document.querySelector('{dialog}').open", timeout=10_000
        )
        target = page.locator(f"{dialog} {link}")
        target.wait_for(state="visible", timeout=10_000)
        box = target.bounding_box()
        assert (
            box
            and 0 <= box["x"]
            and box["x"] + box["width"] <= 390
            and box["y"] + box["height"] <= 844
        ), box
        page.keyboard.press("Escape")
        page.wait_for_function(
            f"() => !document.querySelector('{dialog}').open", timeout=10_000
        )
    # and the navigation works: open the sidebar, follow a chapter link
    page.locator(".primary-toggle:visible").tap()
    page.locator(
        '#pst-primary-sidebar-modal a[href="06-de-boor-and-knot-insertion.html"]'
    ).tap()
    page.wait_for_url("**/06-de-boor-and-knot-insertion.html", timeout=10_000)


def test_equations_and_code_scroll_and_no_page_is_wider_than_a_phone(phone, site):
    page, base = phone
    out, _ = site
    wide_equations = wide_code = 0
    problems = []
    for name in _pages(out)[:-1]:
        page.goto(f"{base}/{name}", wait_until="load")
        if page.evaluate("() => document.querySelectorAll('.math').length"):
            page.wait_for_function(
                "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                timeout=30_000,
            )
            page.evaluate("() => MathJax.startup.promise")
        state = page.evaluate("""() => {
            const W = window.innerWidth;
            const look = sel => [...document.querySelectorAll(sel)].map(e => {
                const r = e.getBoundingClientRect();
                return {wide: e.scrollWidth > e.clientWidth + 1, overflow: getComputedStyle(e).overflowX,
                        right: r.right, width: r.width};
            });
            return {W, page: document.documentElement.scrollWidth,
                    equations: look('mjx-container[display="true"]'),
                    code: look('div.highlight pre, .cell_output pre')};
        }""")
        if state["page"] > state["W"]:
            problems.append(
                f"{name}: the page is {state['page']} px wide on a {state['W']} px screen"
            )
        for what, items in (("equation", state["equations"]), ("code", state["code"])):
            for item in items:
                if item["wide"] and item["overflow"] not in ("auto", "scroll"):
                    problems.append(
                        f"{name}: a wide {what} is cut (overflow-x {item['overflow']})"
                    )
                if item["right"] > state["W"] + 1:
                    problems.append(
                        f"{name}: a {what} runs off the screen (right edge {item['right']:.0f} px)"
                    )
            wide = sum(item["wide"] for item in items)
            if what == "equation":
                wide_equations += wide
            else:
                wide_code += wide
    assert not problems, "\n".join(problems[:20])
    assert wide_equations > 0 and wide_code > 0, (
        "nothing wider than a phone was seen: the test would test nothing"
    )


def test_every_output_picture_opens_full_size(phone):
    page, base = phone
    page.goto(f"{base}/09-the-worked-example.html", wait_until="load")
    pictures = page.evaluate("""() => [...document.querySelectorAll('.cell_output img')].map(i => ({
        src: i.src, link: i.closest('a.nblib-image-link') ? i.closest('a').href : null}))""")
    assert pictures and all(p["link"] == p["src"] for p in pictures), pictures[:3]


# -- print ----------------------------------------------------------------------------------------------
def test_print_stylesheet_drops_the_sidebars_and_wraps_code(site, chromium):
    _, base = site
    context = _context(
        chromium, base, viewport={"width": 794, "height": 1123}
    )  # A4 at 96 dpi
    try:
        page = context.new_page()
        page.emulate_media(media="print")
        page.goto(f"{base}/05-neutrosophic-curves.html", wait_until="load")
        state = page.evaluate("""() => ({
            shown: ['.bd-sidebar-primary', '.bd-sidebar-secondary', '.bd-header', '.bd-header-article']
                .filter(s => {
                    const e = document.querySelector(s);
                    return e && getComputedStyle(e).display !== 'none';
                }),
            clipped: [...document.querySelectorAll('pre')].filter(p => p.scrollWidth > p.clientWidth + 1).length,
            code: document.querySelectorAll('pre').length,
        })""")
        page.emulate_media(
            media="screen"
        )  # the same page on screen does have code wider than its box
        screen = page.evaluate(
            "() => [...document.querySelectorAll('pre')].filter(p => p.scrollWidth > p.clientWidth + 1).length"
        )
    finally:
        context.close()
    assert state["shown"] == [] and state["code"] > 10 and state["clipped"] == 0, state
    assert screen > 0


def test_a_chapter_prints_to_pdf(site, tmp_path):
    import nbformat

    out, _ = site
    builder = _load_builder()
    [pdf] = builder.print_chapters(["05"], tmp_path / "handouts", site=out)
    data = pdf.read_bytes()
    assert data.startswith(b"%PDF-") and len(data) > 50_000
    title = builder.nbtool.title(
        nbformat.read(REPO / "notebooks" / f"{pdf.stem}.ipynb", as_version=4)
    )
    if shutil.which("pdfinfo") and shutil.which("pdftotext"):
        info = subprocess.run(
            ["pdfinfo", str(pdf)], capture_output=True, text=True, check=True
        ).stdout
        pages = int(re.search(r"^Pages:\s+(\d+)", info, re.M).group(1))
        text = subprocess.run(
            ["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True
        ).stdout
        text = " ".join(text.split())
        assert title in text and "Exercises" in text and "YOUR CODE HERE" in text
    else:  # without poppler: Chromium's page objects and the document title it stores
        pages = len(re.findall(rb"/Type\s*/Page(?!s)", data))
        stored = re.search(rb"/Title\s*<FEFF([0-9A-Fa-f]*)>", data)
        assert stored and title in bytes.fromhex(stored.group(1).decode()).decode(
            "utf-16-be"
        )
    assert pages >= 5, f"{pages} pages"
