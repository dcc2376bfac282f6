"""Google Colab as a target: every notebook opens, installs and runs there.

Colab opens one notebook file, with no checkout of the repository, on its own
preinstalled versions of numpy, scipy, sympy and matplotlib. These tests check
what can be checked without Colab:

- every notebook's badge and setup cell are what ``tools/stamp_notebooks.py``
  writes from pyproject.toml (nothing has drifted);
- the badge opens the notebook's own path at the pinned ref, and the setup cell
  installs the package only inside Colab, pinned to a tag or a commit;
- the declared dependency bounds admit Colab's preinstalled versions (listed in
  ``.ci/colab-*.txt``, the files .ci/run installs), so installing the package
  there upgrades nothing;
- notebooks read no repository file, write only under ``tempfile`` folders, and
  import nothing beyond the standard library, the package and its dependencies.

.ci/run then executes every notebook on those pinned versions.
"""

from __future__ import annotations

import ast
import importlib.util
import re
import sys
import tomllib
from pathlib import Path

import nbformat
import pytest
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
STACKS = sorted((ROOT / ".ci").glob("colab-*.txt"))
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))

BADGE = re.compile(
    r"^\[!\[Open In Colab\]\(https://colab\.research\.google\.com/assets/colab-badge\.svg\)\]\((?P<url>[^)\s]+)\)$"
)
TAG = re.compile(r"^v\d+(\.\d+)*((a|b|rc)\d+)?(\.post\d+)?$")
COMMIT = re.compile(r"^[0-9a-f]{40}$")
PACKAGE_SPEC = re.compile(r"^eom-course @ git\+(?P<repository>https://\S+?)@(?P<ref>[^@\s]+)$")

needs_notebooks = pytest.mark.skipif(not NOTEBOOKS, reason="no notebooks/NN_*.ipynb yet")


def _ids(paths):
    return [p.name for p in paths]


def _stamp_tool():
    spec = importlib.util.spec_from_file_location("stamp_notebooks", ROOT / "tools" / "stamp_notebooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _colab_config() -> tuple[str, str]:
    config = PYPROJECT["tool"]["eom-course"]["colab"]
    return config["repository"].rstrip("/"), config["ref"]


def _code_cells(path: Path) -> list[str]:
    nb = nbformat.read(path, as_version=4)
    return [c.source for c in nb.cells if c.cell_type == "code"]


def _parse(source: str, where: str) -> ast.Module:
    # IPython magics and shell escapes are not Python; the checks below do not need them.
    lines = ["pass" if line.lstrip().startswith(("%", "!")) else line for line in source.split("\n")]
    try:
        return ast.parse("\n".join(lines))
    except SyntaxError as exc:
        pytest.fail(f"{where}: not valid Python: {exc}")


def _stack(path: Path) -> tuple[Version, dict[str, Version]]:
    """Python version and ``{package: pinned version}`` of one .ci/colab-*.txt file."""
    text = path.read_text(encoding="utf-8")
    python = re.search(r"^# python: *(\S+)$", text, re.MULTILINE)
    assert python, f"{path.name} names no Python version ('# python: 3.x')"
    pins = {}
    for line in text.splitlines():
        if line.strip() and not line.startswith("#"):
            req = Requirement(line)
            (spec,) = req.specifier
            assert spec.operator == "==", f"{path.name}: {line!r} must pin an exact version"
            pins[canonicalize_name(req.name)] = Version(spec.version)
    return Version(python.group(1)), pins


# --- badge and setup cell ------------------------------------------------------------


def test_stacks_are_listed():
    names = {p.name for p in STACKS}
    assert {"colab-current.txt", "colab-older.txt"} <= names, f"expected Colab's two stacks in .ci/, found {names}"


def test_pinned_ref_is_a_release_tag_or_commit():
    repository, ref = _colab_config()
    assert repository.startswith("https://github.com/"), f"Colab opens notebooks from GitHub, not {repository}"
    assert TAG.match(ref) or COMMIT.match(ref), (
        f"[tool.eom-course.colab] ref = {ref!r} is neither a release tag (v1.2.3) nor a 40-digit commit: "
        "a branch moves, so a notebook would install helpers newer than itself"
    )
    if TAG.match(ref):
        version = PYPROJECT["project"]["version"]
        assert ref == f"v{version}", (
            f"the notebooks install release {ref} but pyproject.toml declares version {version}; "
            "pin the release the notebooks belong to"
        )


def test_repository_address_agrees_with_project_urls():
    repository, _ = _colab_config()
    source = PYPROJECT["project"]["urls"]["Source"].rstrip("/")
    assert source == repository, f"[project.urls] Source is {source} but Colab installs from {repository}"


@needs_notebooks
def test_no_notebook_drifted_from_stamp_tool(capsys):
    """What `python tools/stamp_notebooks.py --check` reports, as a test."""
    status = _stamp_tool().main(["--check"])
    out = capsys.readouterr().out
    assert status == 0, out


@needs_notebooks
def test_stamp_check_notices_a_drifted_badge():
    """The drift check is not vacuous: a notebook pinned to a branch is restamped."""
    tool = _stamp_tool()
    repository, ref = _colab_config()
    path = NOTEBOOKS[0]
    nb = nbformat.read(path, as_version=4)
    nb.cells[0].source = nb.cells[0].source.replace(f"/blob/{ref}/", "/blob/main/", 1)
    drifted = nbformat.writes(nb)
    restamped = nbformat.writes(tool.stamp(nb, path.name, repository, ref))
    assert "/blob/main/" in drifted
    assert restamped != drifted and "/blob/main/" not in restamped


@needs_notebooks
@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_badge_opens_the_notebooks_own_path(path):
    repository, ref = _colab_config()
    nb = nbformat.read(path, as_version=4)
    assert nb.cells and nb.cells[0].cell_type == "markdown", f"{path.name}: cell 0 must be markdown with the badge"
    first_line = nb.cells[0].source.split("\n")[0]
    match = BADGE.match(first_line)
    assert match, f"{path.name}: the first line of cell 0 is not an Open-in-Colab badge: {first_line!r}"
    slug = repository.removeprefix("https://github.com/")
    expected = f"https://colab.research.google.com/github/{slug}/blob/{ref}/notebooks/{path.name}"
    assert match["url"] == expected, f"{path.name}: badge opens {match['url']}, expected {expected}"


def _is_colab_test(node: ast.expr) -> bool:
    """``"google.colab" in sys.modules``"""
    return (
        isinstance(node, ast.Compare)
        and isinstance(node.left, ast.Constant)
        and node.left.value == "google.colab"
        and len(node.ops) == 1
        and isinstance(node.ops[0], ast.In)
        and ast.unparse(node.comparators[0]) == "sys.modules"
    )


@needs_notebooks
@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_setup_cell_installs_a_pinned_release_only_in_colab(path):
    repository, ref = _colab_config()
    cells = _code_cells(path)
    assert cells, f"{path.name}: no code cells"
    tree = _parse(cells[0], f"{path.name} setup cell")
    guarded = []
    for stmt in tree.body:
        if isinstance(stmt, ast.Import) and [a.name for a in stmt.names] == ["sys"]:
            continue
        assert isinstance(stmt, ast.If) and _is_colab_test(stmt.test) and not stmt.orelse, (
            f'{path.name}: the first code cell must do nothing outside `if "google.colab" in sys.modules:`; '
            f"found {ast.unparse(stmt)!r}"
        )
        guarded.extend(stmt.body)
    assert guarded, f"{path.name}: the first code cell is not the Colab setup cell"
    specs = [
        node.value
        for stmt in guarded
        for node in ast.walk(stmt)
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and "git+" in node.value
    ]
    assert len(specs) == 1, f"{path.name}: the setup cell should install exactly one package from git, found {specs}"
    match = PACKAGE_SPEC.match(specs[0])
    assert match, f"{path.name}: {specs[0]!r} is not 'eom-course @ git+<repository>@<ref>'"
    assert match["repository"] == repository, f"{path.name}: installs from {match['repository']}, not {repository}"
    assert TAG.match(match["ref"]) or COMMIT.match(match["ref"]), (
        f"{path.name}: installs ref {match['ref']!r}, which is not a release tag or commit"
    )
    assert match["ref"] == ref, f"{path.name}: installs {match['ref']} but pyproject.toml pins {ref}"


# --- dependency bounds against Colab's preinstalled versions ---------------------------


@pytest.mark.parametrize("stack", STACKS, ids=_ids(STACKS))
def test_dependencies_admit_colabs_preinstalled_versions(stack):
    python, pins = _stack(stack)
    requires_python = SpecifierSet(PYPROJECT["project"]["requires-python"])
    assert requires_python.contains(python), f"requires-python {requires_python} excludes Colab's Python {python}"
    for line in PYPROJECT["project"]["dependencies"]:
        req = Requirement(line)
        name = canonicalize_name(req.name)
        assert name in pins, (
            f"dependency {req.name} is not preinstalled in Colab as far as {stack.name} knows; "
            "installing the package there would add it (record its Colab version in the file, or drop it)"
        )
        assert req.specifier.contains(pins[name], prereleases=True), (
            f"{line!r} excludes Colab's {req.name} {pins[name]} ({stack.name}): installing the package in Colab "
            "would replace a preinstalled version; lower the bound"
        )


@pytest.mark.parametrize("stack", STACKS, ids=_ids(STACKS))
def test_dev_extra_admits_colabs_ipykernel(stack):
    """The dev extra is not installed in Colab, but it must not need a newer kernel than Colab runs."""
    _, pins = _stack(stack)
    dev = [Requirement(r) for r in PYPROJECT["project"]["optional-dependencies"]["dev"]]
    (ipykernel,) = [r for r in dev if canonicalize_name(r.name) == "ipykernel"]
    colab = pins["ipykernel"]
    assert ipykernel.specifier.contains(colab), f"{ipykernel} excludes Colab's ipykernel {colab} ({stack.name})"


def test_bound_check_can_fail():
    """A bound above Colab's version is caught by the same comparison the test above makes."""
    _, pins = _stack(ROOT / ".ci" / "colab-older.txt")
    too_new = Requirement(f"numpy>={pins['numpy'].major}.{pins['numpy'].minor + 1}")
    assert not too_new.specifier.contains(pins["numpy"])


# --- notebooks read no repository file and write only to temporary folders -------------

#: Calls that read a file named by their first argument (or by the object they are called on).
READS = {"open", "read_text", "read_bytes", "loadtxt", "genfromtxt", "load", "fromfile", "imread", "loadmat"}
READS |= {"read_csv", "read_json", "read_excel", "read_pickle", "read_parquet"}
#: Calls that write a file.
WRITES = {"savefig", "save", "savetxt", "savez", "savez_compressed", "write_text", "write_bytes", "tofile"}
WRITES |= {"to_csv", "to_json", "to_pickle", "savemat", "mkdir", "touch", "write_html", "write_image"}
#: What a notebook may import: the standard library, the package, its
#: dependencies, and IPython (always there in a kernel).
IMPORTABLE = {"eom_course", "numpy", "scipy", "sympy", "matplotlib", "mpl_toolkits", "IPython"}
IMPORTABLE |= set(sys.stdlib_module_names)


def _call_name(node: ast.Call) -> str | None:
    if isinstance(node.func, ast.Name):
        return node.func.id
    if isinstance(node.func, ast.Attribute):
        return node.func.attr
    return None


def _string_constants(node: ast.AST) -> list[str]:
    return [n.value for n in ast.walk(node) if isinstance(n, ast.Constant) and isinstance(n.value, str)]


def _literal_path(node: ast.AST) -> str | None:
    """The file name if ``node`` is a bare string or ``Path("...")``: relative to the working folder."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.Call) and _call_name(node) in ("Path", "PurePath", "open") and node.args:
        return _literal_path(node.args[0])
    return None


#: Methods of pathlib.Path: the path is the object they are called on.
PATH_METHODS = {"read_text", "read_bytes", "write_text", "write_bytes", "mkdir", "touch"}


def _path_operands(call: ast.Call) -> list[ast.AST]:
    """The expressions that name the file: the object a Path method is called on, else the first argument."""
    if isinstance(call.func, ast.Attribute) and (call.func.attr in PATH_METHODS or not call.args):
        return [call.func.value]
    return list(call.args[:1]) + [k.value for k in call.keywords if k.arg in ("file", "fname", "path")]


def io_problems(source: str, where: str) -> list[str]:
    """What in one cell's code reads from or writes to the working folder or the repository."""
    problems = []
    tree = _parse(source, where)
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            if "../" in node.value or "..\\" in node.value:
                problems.append(f"{where}: a path into the folder above, {node.value!r}")
            if re.match(r"^(\./)?(notebooks|src|tests|tools|data|benchmarks)/", node.value):
                problems.append(f"{where}: a path into the repository, {node.value!r}")
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            modules = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            for module in modules:
                if node.__class__ is ast.ImportFrom and node.level:
                    problems.append(f"{where}: a relative import")
                elif module.split(".")[0] not in IMPORTABLE:
                    problems.append(f"{where}: imports {module}, which is not a dependency of the package")
        if isinstance(node, ast.Call):
            name = _call_name(node)
            if name in ("chdir",) or ast.unparse(node.func).startswith("sys.path."):
                problems.append(f"{where}: {ast.unparse(node.func)}() changes where files or modules are found")
            if name in READS | WRITES:
                if name == "load" and not node.args:
                    continue
                # A literal file name is relative to the working folder: the repository when run from a checkout.
                named = [s for s in map(_literal_path, _path_operands(node)) if s and not s.startswith("/")]
                if named:
                    problems.append(f"{where}: {name}() names a file in the working folder, {named[0]!r}")
    return problems


@needs_notebooks
@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_notebook_reads_no_repository_file_and_writes_only_to_temporary_folders(path):
    cells = _code_cells(path)
    problems = [p for i, source in enumerate(cells) for p in io_problems(source, f"{path.name} code cell {i}")]
    assert not problems, "\n".join(problems)
    writes = [
        node
        for source in cells
        for node in ast.walk(_parse(source, path.name))
        if isinstance(node, ast.Call) and _call_name(node) in WRITES
    ]
    opens_for_writing = [
        node
        for source in cells
        for node in ast.walk(_parse(source, path.name))
        if isinstance(node, ast.Call)
        and _call_name(node) == "open"
        and any(set("wax+") & set(s) for a in node.args[1:2] for s in _string_constants(a))
    ]
    if writes or opens_for_writing:
        assert any("tempfile" in source for source in cells), (
            f"{path.name} writes files but never uses tempfile: write under tempfile.TemporaryDirectory()"
        )


@pytest.mark.parametrize(
    "source",
    [
        "open('data.csv').read()",
        "from pathlib import Path\nPath('results/x.txt').read_text()",
        "import numpy as np\nnp.loadtxt('../data/x.txt')",
        "fig.savefig('figure.png')",
        "import sys\nsys.path.insert(0, '../src')",
        "import pandas",
    ],
)
def test_io_check_catches_repository_reads_and_stray_writes(source):
    assert io_problems(source, "example")


@pytest.mark.parametrize(
    "source",
    [
        "import tempfile\nfrom pathlib import Path\nwith tempfile.TemporaryDirectory() as d:\n"
        "    p = Path(d) / 'x.txt'\n    p.write_text('1')\n    print(p.read_text())",
        "import numpy as np\nx = np.linspace(0, 1, 5)",
        "from eom_course.animation import show_animation",
        "import tempfile\nwith tempfile.TemporaryDirectory() as d:\n    fig.savefig(Path(d) / 'figure.png')",
    ],
)
def test_io_check_accepts_temporary_files_and_plain_code(source):
    assert io_problems(source, "example") == []
