"""The layers of the dlsm package (docs/architecture.md), bottom to top: the user API
(dlsm/*.py: scenes, building and running a model, datasets, calibration), dlsm.studies (probes and
benches built on it), dlsm.analysis (crack measurement, statistics, figures, the report) and
dlsm.workflow (the steps the Snakemake scripts call). A module imports only from its own layer or
those below it, lazy imports inside functions included. dlsm.cli is the command line, above all.
(tests/analysis/test_layers.py checks the layers inside dlsm.analysis.)"""
import ast
from pathlib import Path

import pytest

import dlsm

PACKAGE = Path(dlsm.__file__).resolve().parent
LAYERS = ["api", "studies", "analysis", "workflow"]  # bottom to top


def _layer_of(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "dlsm":
        return None
    if len(parts) == 1 or parts[1] in ("_core", "cli"):
        return "cli" if parts[1:2] == ["cli"] else "api"
    return parts[1] if parts[1] in LAYERS else "api"


def _modules():
    import dlsm.analysis  # noqa: F401  (its folder is mapped into the package)

    for path in sorted(PACKAGE.glob("*.py")):
        yield path, "cli" if path.stem == "cli" else "api", "dlsm"
    for layer in ("studies", "workflow"):
        for path in sorted((PACKAGE / layer).glob("*.py")):
            yield path, layer, f"dlsm.{layer}"
    root = Path(dlsm.analysis.__file__).resolve().parent
    for path in sorted(root.rglob("*.py")):
        pkg = ".".join(["dlsm", "analysis", *path.relative_to(root).parent.parts])
        yield path, "analysis", pkg


def _imported(path: Path, package: str):
    """Absolute names of every dlsm module `path` imports (relative imports resolved)."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
                if node.module is None:  # from . import x: x may be a module
                    yield from (f"{name}.{a.name}" for a in node.names)
                    continue
                yield name
            else:
                yield node.module or ""


MODULES = list(_modules())


@pytest.mark.parametrize("path, layer, package", MODULES, ids=[str(p.name) for p, _, _ in MODULES])
def test_a_module_imports_no_layer_above_its_own(path, layer, package):
    if layer == "cli":
        return  # the command line sits on top of every layer
    mine = LAYERS.index(layer)
    for name in _imported(path, package):
        other = _layer_of(name)
        assert other != "cli", f"{path.name} imports the command line ({name})"
        if other is not None:
            assert LAYERS.index(other) <= mine, f"{layer} module {path.name} imports {name} ({other} is above it)"


def test_the_rule_catches_an_upward_import(tmp_path):
    """The check can fail: a studies module importing dlsm.analysis is reported."""
    bad = tmp_path / "bad.py"
    bad.write_text("def f():\n    from dlsm.analysis.measure.crack_network import crack_network\n")
    names = list(_imported(bad, "dlsm.studies"))
    assert "dlsm.analysis.measure.crack_network" in names
    assert LAYERS.index(_layer_of(names[0])) > LAYERS.index("studies")
    assert _layer_of("dlsm.spring_calibration") == "api" and _layer_of("dlsm.workflow.steps") == "workflow"
