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
    "agents": {"core", "agents"},  # agents know no world and no reasoner but through the core
    # recording reads what the worlds and the runner write; of experiments, only its statistics
    # (see test_recording_takes_only_statistics_from_experiments)
    "recording": {"core", "envs", "recording", "experiments"},
    "experiments": {"core", "envs", "reasoners", "agents", "recording", "experiments"},  # all but cli
}
SHARED = {"errors", "safeio", "interrupts", ""}  # "": the package root (exrap_drive/__init__.py)
SUBMODULES = {p.stem if p.is_file() else p.name for p in PKG.iterdir()
              if (p.suffix == ".py" and p.stem != "__init__") or (p / "__init__.py").is_file()}


def _layer(dotted: str) -> str | None:
    parts = dotted.split(".")
    if parts[0] != "exrap_drive":
        return None
    return parts[1] if len(parts) > 1 else ""


def _imports(path: Path, package: list[str] | None = None) -> set[str]:
    """The exrap_drive layers a module imports, at any depth (lazy imports in functions too):
    `import exrap_drive.x`, `from exrap_drive.x import y`, `from exrap_drive import x`,
    relative imports and `importlib.import_module("exrap_drive.x")` with a literal name."""
    package = package or ["exrap_drive", *path.parent.relative_to(PKG).parts]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        found = []
        if isinstance(node, ast.Import):
            found = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package[: len(package) - (node.level - 1)]
                base = ".".join(up + ([base] if base else []))
            found = [base]
            if base == "exrap_drive":  # from exrap_drive import experiments
                found += [f"exrap_drive.{a.name}" for a in node.names if a.name in SUBMODULES]
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", "")) \
                == "import_module" and node.args and isinstance(node.args[0], ast.Constant):
            found = [str(node.args[0].value)]
        for name in found:
            layer = _layer(name)
            if layer is not None:
                out.add(layer)
    return out


@pytest.mark.parametrize("layer", sorted(ALLOWED))
def test_a_layer_imports_only_the_layers_below_it(layer):
    bad = {}
    for path in sorted((PKG / layer).rglob("*.py")):
        up = _imports(path) - ALLOWED[layer] - SHARED
        if up:
            bad[str(path.relative_to(PKG))] = sorted(up)
    assert not bad, f"imports up the layers: {bad}"


def test_home_sim_knows_nothing_of_exrap():
    bad = {str(p.relative_to(PKG.parent)): sorted(_imports(p, ["home_sim"]))
           for p in sorted((PKG.parent / "home_sim").rglob("*.py")) if _imports(p, ["home_sim"])}
    assert not bad, f"home_sim imports exrap_drive: {bad}"


def test_recording_takes_only_statistics_from_experiments():
    graph = _module_graph()
    stats = "exrap_drive.experiments.stats"
    bad = {m: sorted(d for d in deps if d.startswith("exrap_drive.experiments") and d != stats)
           for m, deps in graph.items() if m.startswith("exrap_drive.recording")}
    assert not {m: d for m, d in bad.items() if d}


@pytest.mark.parametrize("line", [
    "import exrap_drive.experiments.runner",
    "from exrap_drive.experiments.schedules import builtin_schedules",
    "from exrap_drive import experiments",
    "from ...experiments import runner",
    "from ... import agents",
    "from ...agents import bounds",
    "def f():\n    import importlib\n    importlib.import_module('exrap_drive.recording.writer')",
])
def test_every_form_of_an_upward_import_is_caught(tmp_path, line):
    """The checker itself: each form, in a module read as if it stood in envs/sumo/, is seen."""
    module = tmp_path / "probe.py"
    module.write_text(line + "\n")
    assert _imports(module, ["exrap_drive", "envs", "sumo"]) - ALLOWED["envs"] - SHARED


def _module_graph() -> dict[str, set[str]]:
    """Module -> the package modules it imports (lazy imports in functions too), for exrap_drive
    and home_sim."""
    mods = {}
    for root in (PKG, PKG.parent / "home_sim"):
        for p in root.rglob("*.py"):
            name = ".".join(p.relative_to(PKG.parent).with_suffix("").parts).removesuffix(".__init__")
            mods[name] = p
    graph = {}
    for name, p in mods.items():
        pkg = name.split(".") if p.name == "__init__.py" else name.split(".")[:-1]
        deps = set()
        for node in ast.walk(ast.parse(p.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join(pkg[: len(pkg) - (node.level - 1)] + ([base] if base else []))
                names = [base] + [f"{base}.{a.name}" for a in node.names]
            for n in names:
                while n and n not in mods:
                    n = n.rpartition(".")[0]
                # a package's own __init__ is not a dependency of its modules
                if n and n != name and not name.startswith(n + "."):
                    deps.add(n)
        graph[name] = deps
    return graph


def _circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan's algorithm)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_two_modules_import_each_other():
    """No import circle, however long and however lazy (network <-> validate and report <-> sweep
    were two): each module can be read knowing only what it imports. A package's __init__ is
    not counted as a dependency of its own modules (agents/__init__ imports its modules for
    their registration)."""
    assert _circles(_module_graph()) == []


def test_the_circle_finder_sees_a_circle():
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
