"""The measures of the package's shape anyone can rerun: layers that import one way, no import cycle,
no private cross-module use, torch only in hybridloc.net, no module over 400 lines, a short step()."""

import ast
import inspect
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "hybridloc"

#: Lower layers never import higher ones (lazy imports inside functions count too).
LAYERS = {
    0: ("errors", "io_utils", "geometry", "config", "resources", "sensors", "stats", "threadchoice", "vecmath",
        "kernelcache", ""),
    1: ("raycast", "grid", "map_io", "mapping", "formats"),
    2: ("mcl", "net", "sim", "datasets"),
    3: ("hybrid", "schema"),
    4: ("eval",),
    5: ("apps", "bench"),
    6: ("cli", "__main__"),
}
LAYER_OF = {name: layer for layer, names in LAYERS.items() for name in names}


def _modules() -> dict[str, Path]:
    out = {}
    for p in PKG.rglob("*.py"):
        parts = list(p.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


MODULES = _modules()


def _resolve(name: str) -> str:
    while name and name not in MODULES:
        name = name.rsplit(".", 1)[0] if "." in name else ""
    return name


def _imports(mod: str, path: Path) -> list[tuple[str, list[str]]]:
    """(imported hybridloc module, imported names) for every import statement of a module."""
    pkg = mod if path.name == "__init__.py" else mod.rsplit(".", 1)[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(_resolve(a.name), []) for a in node.names if a.name.startswith("hybridloc")]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(pkg.split(".")[: len(pkg.split(".")) - node.level + 1] + ([base] if base else []))
            if base.startswith("hybridloc"):
                for a in node.names:
                    full = f"{base}.{a.name}"
                    out.append((full if full in MODULES else _resolve(base), [a.name]))
    return [(m, n) for m, n in out if m and m != mod]


GRAPH = {m: _imports(m, p) for m, p in MODULES.items()}


def _layer(mod: str) -> int:
    top = mod.split(".")[1] if mod.count(".") else ""
    assert top in LAYER_OF, f"{mod}: place hybridloc.{top} in a layer of tests/test_architecture.py"
    return LAYER_OF[top]


def test_layers_import_one_way():
    bad = [f"{m} (layer {_layer(m)}) imports {d} (layer {_layer(d)})" for m, deps in GRAPH.items() for d, _ in deps
           if _layer(d) > _layer(m)]
    assert bad == []


def test_no_import_cycle():
    edges = {m: {d for d, _ in deps} for m, deps in GRAPH.items()}
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v):  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges[v]:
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
                cycles.append(sorted(comp))

    sys.setrecursionlimit(max(10_000, sys.getrecursionlimit()))
    for v in edges:
        if v not in index:
            visit(v)
    assert cycles == []


def test_no_private_names_across_modules():
    bad = [f"{m} imports {n} from {d}" for m, deps in GRAPH.items() for d, names in deps for n in names
           if n.startswith("_") and not n.startswith("__")]
    for m, p in MODULES.items():  # module._private attribute use on an imported hybridloc module
        tree = ast.parse(p.read_text())
        aliases = {a.asname or a.name for node in ast.walk(tree) if isinstance(node, ast.Import)
                   for a in node.names if a.name.startswith("hybridloc")}
        aliases |= {a.asname or a.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
                    for a in node.names if f"{node.module}.{a.name}" in MODULES}
        bad += [f"{m} uses {n.value.id}.{n.attr}" for n in ast.walk(tree) if isinstance(n, ast.Attribute)
                and isinstance(n.value, ast.Name) and n.value.id in aliases and n.attr.startswith("_")
                and not n.attr.startswith("__")]
    assert bad == []


def test_torch_only_where_needed():
    code = "import hybridloc.mcl, hybridloc.hybrid, hybridloc.schema, hybridloc.net.params, sys; " \
           "import hybridloc.net.onnx_predictor, hybridloc.net.runtime, hybridloc.net.inputs, hybridloc.net.moments; " \
           "print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "False"
    users = sorted(m for m, p in MODULES.items() if not m.startswith(("hybridloc.net", "hybridloc.bench"))
                   and m != "hybridloc.mcl.torch_field"  # the opt-in torch scan backend, imported only when chosen
                   and any(isinstance(n, (ast.Import, ast.ImportFrom)) and "torch" in
                           ([a.name.split(".")[0] for a in n.names] if isinstance(n, ast.Import)
                            else [(n.module or "").split(".")[0]]) for n in ast.walk(ast.parse(p.read_text()))))
    assert users == []  # torch only in hybridloc.net, the torch scan backend and the benchmarks that time it


@pytest.mark.parametrize("tree", ["hybridloc", "tests"])
def test_no_module_over_400_lines(tree):
    long = {str(p.relative_to(ROOT)): n for p in (ROOT / tree).rglob("*.py")
            if (n := len(p.read_text().splitlines())) > 400}
    assert long == {}


def test_step_reads_as_a_short_composition():
    from hybridloc.hybrid import HybridLocalizer
    from hybridloc.mcl import MonteCarloLocalizer

    assert len(inspect.getsource(HybridLocalizer.step).splitlines()) < 40
    assert len(inspect.getsource(MonteCarloLocalizer.update).splitlines()) < 40
