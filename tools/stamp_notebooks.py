"""Write every notebook's Open-in-Colab badge and Colab setup cell from pyproject.toml.

    python tools/stamp_notebooks.py          # restamp notebooks/NN_*.ipynb in place
    python tools/stamp_notebooks.py --check  # exit 1 and list notebooks that have drifted

The repository address and the pinned ref live in one place,
``[tool.eom-course.colab]`` in pyproject.toml. The badge is the first line of
the first (markdown) cell; the setup cell is the first code cell. Nothing else
in a notebook is touched, so stored outputs stay valid.
"""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
SETUP_MARKER = "# Setup for Google Colab"


def colab_config(root: Path = ROOT) -> tuple[str, str]:
    """``(repository URL, ref)`` from pyproject.toml."""
    config = tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["eom-course"]["colab"]
    return config["repository"].rstrip("/"), config["ref"]


def badge_line(repository: str, ref: str, notebook: str) -> str:
    slug = repository.removeprefix("https://github.com/")
    url = f"https://colab.research.google.com/github/{slug}/blob/{ref}/notebooks/{notebook}"
    return f"[![Open In Colab](https://colab.research.google.com/assets/colab-badge.svg)]({url})"


def setup_source(repository: str, ref: str) -> str:
    return "\n".join(
        [
            f"{SETUP_MARKER}: install the course's helper package, pinned to the",
            "# release these notebooks belong to. Anywhere else it is installed already.",
            "import sys",
            "",
            'if "google.colab" in sys.modules:',
            "    import subprocess",
            "",
            f'    package = "eom-course @ git+{repository}@{ref}"',
            '    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", package], check=True)',
        ]
    )


def stamp(nb: nbformat.NotebookNode, name: str, repository: str, ref: str) -> nbformat.NotebookNode:
    """Return ``nb`` with its badge and setup cell written for ``name`` (the file name)."""
    first = nb.cells[0] if nb.cells else None
    if first is None or first.cell_type != "markdown":
        raise ValueError(f"{name}: the first cell must be a markdown cell holding the badge and the title.")
    lines = first.source.split("\n")
    if lines and "colab.research.google.com" in lines[0]:
        lines = lines[1:]
        if lines and lines[0] == "":
            lines = lines[1:]
    first.source = "\n".join([badge_line(repository, ref, name), "", *lines])
    setup = next((c for c in nb.cells if c.cell_type == "code"), None)
    if setup is None or not setup.source.startswith(SETUP_MARKER):
        new = nbformat.v4.new_code_cell(setup_source(repository, ref))
        nb.cells.insert(1, new)
    else:
        setup.source = setup_source(repository, ref)
    return nb


def main(argv: list[str]) -> int:
    check = "--check" in argv
    repository, ref = colab_config()
    drifted = []
    for path in sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")):
        text = path.read_text(encoding="utf-8")
        nb = nbformat.reads(text, as_version=4)
        new = nbformat.writes(stamp(nb, path.name, repository, ref)) + "\n"
        if new != text:
            drifted.append(path.name)
            if not check:
                path.write_text(new, encoding="utf-8")
    if check and drifted:
        print("Notebooks whose badge or setup cell differ from pyproject.toml:", *drifted, sep="\n  ")
        print("Run `python tools/stamp_notebooks.py` to restamp them.")
        return 1
    print(f"{'checked' if check else 'stamped'} notebooks; {len(drifted)} {'drifted' if check else 'changed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
