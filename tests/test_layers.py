"""The package's layers import downward only: core knows no world, worlds know no experiment."""

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "exrap_drive"
# A layer may import itself and what is listed for it (and the package's small shared modules).
ALLOWED = {
    "core": {"core"},
    "envs": {"core", "envs"},
    "reasoners": {"core", "reasoners"},
}
SHARED = {"errors", "safeio", "interrupts"}


def _imports(path: Path) -> set[str]:
    """The exrap_drive subpackages a module imports, at any depth (lazy imports too)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
            [node.module or ""] if isinstance(node, ast.ImportFrom) and node.level == 0 else []
        for name in names:
            parts = name.split(".")
            if parts[0] == "exrap_drive" and len(parts) > 1:
                out.add(parts[1])
    return out


@pytest.mark.parametrize("layer", sorted(ALLOWED))
def test_a_layer_imports_only_the_layers_below_it(layer):
    bad = {}
    for path in sorted((PKG / layer).rglob("*.py")):
        up = _imports(path) - ALLOWED[layer] - SHARED
        if up:
            bad[str(path.relative_to(PKG))] = sorted(up)
    assert not bad, f"imports up the layers: {bad}"
