"""The layers of analysis/: measure/ imports neither study/ nor present/, study/ never imports
present/ or matplotlib (numbers never import pictures); imports are absolute; writing and loading
go through dlsm.atomic and dlsm.dataset only."""
import ast
from pathlib import Path

import pytest

import dlsm.analysis

ROOT = Path(dlsm.analysis.__file__).resolve().parent
FORBIDDEN = {
    "measure": ("dlsm.analysis.study", "dlsm.analysis.present", "matplotlib"),
    "study": ("dlsm.analysis.present", "matplotlib"),
    "present": (),
}


def _modules(layer):
    return sorted((ROOT / layer).glob("*.py"))


def _imports(path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield from ((a.name, 0) for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            yield node.module or "", node.level


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_a_layer_imports_only_the_layers_below_it(layer):
    assert _modules(layer), f"no modules in analysis/{layer}"
    for path in _modules(layer):
        for name, level in _imports(path):
            assert level == 0, f"{path.name}: relative import (use dlsm.analysis.{layer}.…)"
            assert not name.startswith(FORBIDDEN[layer]), f"analysis/{layer}/{path.name} imports {name}"


def test_no_private_atomic_write_run_loader_or_hdf5_setting():
    for path in ROOT.rglob("*.py"):
        text = path.read_text()
        for pattern in ("os.replace", "mkstemp", ".replace(path)", "HDF5_USE_FILE_LOCKING", "open_dataset("):
            assert pattern not in text, f"{path.relative_to(ROOT)}: {pattern} (use dlsm.atomic / dlsm.dataset)"
