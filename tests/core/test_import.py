"""``import nblib`` stays light: the heavy optional packages are imported on first use only."""

import json
import subprocess
import sys

HEAVY = ("sympy", "scipy", "matplotlib", "ipywidgets")


def _modules_after(code):
    script = (
        code
        + "\nimport json, sys\nprint(json.dumps(sorted(m.split('.')[0] for m in sys.modules)))"
    )
    out = subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    return set(json.loads(out.stdout.strip().splitlines()[-1]))


def test_import_nblib_does_not_import_heavy_packages():
    loaded = _modules_after(
        "import nblib\n"
        "s = nblib.NBSplineSurface(nblib.paper_example(), order_u=4, order_w=3)\n"
        "s.evaluate(*s.params(5)); s.evaluate_at([0.5], [0.5])\n"
        "nblib.quarter_circle(); nblib.score(0.5, 0.5, 0.5); nblib.fit_surface\n"
        "nblib.ControlNet.from_json(nblib.paper_example().to_json())\n"
        "dir(nblib)"
    )
    assert "nblib" in loaded and "numpy" in loaded
    assert not loaded & set(HEAVY), sorted(loaded & set(HEAVY))


def test_symbolic_names_load_sympy_on_first_use():
    loaded = _modules_after("import nblib\nnblib.symbolic_basis")
    assert "sympy" in loaded
    assert not loaded & {"scipy", "matplotlib", "ipywidgets"}
