"""The stored outputs are a regression test: show that nbval fails when one changes.

A copy of notebook 03 has one stored number altered (the critical rate, in the
fourth decimal) and nbval, run on the copy exactly as ``pytest`` runs it on the
notebooks, must fail on that cell and only that cell. The unaltered copy must
pass, so the failure is caused by the change and nothing else.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "03_bodies_and_loads.ipynb"
STORED = re.compile(r"critical rate: (\d+\.\d{4}) rad/s")


def run_nbval(path: Path) -> subprocess.CompletedProcess:
    cmd = [
        sys.executable,
        "-m",
        "pytest",
        "-p",
        "no:cacheprovider",
        "--nbval",
        "--nbval-current-env",
        f"--nbval-sanitize-with={ROOT / 'tests' / 'nbval_sanitize.cfg'}",
        "-o",
        "addopts=",
        "-q",
        str(path),
    ]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=path.parent, timeout=300)


def altered_copy(tmp_path: Path) -> tuple[Path, int]:
    """Write a copy with the stored critical rate raised by 1e-4; return it and the code cell's index."""
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # nbval numbers the code cells only
    for index, cell in enumerate(c for c in nb.cells if c.cell_type == "code"):
        for output in cell.get("outputs", []):
            match = STORED.search(output.get("text", ""))
            if match:
                stored = match.group(1)
                wrong = f"{float(stored) + 0.0001:.4f}"
                output["text"] = output["text"].replace(stored, wrong, 1)
                path = tmp_path / "altered.ipynb"
                nbformat.write(nb, path)
                return path, index
    raise AssertionError(f"{NOTEBOOK.name} no longer prints 'critical rate: X.XXXX rad/s'; update this test.")


@pytest.mark.slow
def test_nbval_fails_when_a_stored_number_changes(tmp_path):
    pristine = tmp_path / "pristine.ipynb"
    shutil.copy(NOTEBOOK, pristine)
    ok = run_nbval(pristine)
    assert ok.returncode == 0, f"the unaltered notebook must pass nbval:\n{ok.stdout[-2000:]}"

    altered, index = altered_copy(tmp_path)
    bad = run_nbval(altered)
    assert bad.returncode == 1, f"nbval must fail on the altered number:\n{bad.stdout[-2000:]}"
    failed = re.findall(r"FAILED \S+::Cell (\d+)", bad.stdout)
    assert failed == [str(index)], f"expected exactly cell {index} to fail, got {failed}:\n{bad.stdout[-2000:]}"
