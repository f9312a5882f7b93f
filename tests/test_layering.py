"""The package's layers, checked on its source (DESIGN.md, "Layering").

* a domain package (``cps_lirl.domains.<name>``) imports the core, never another domain;
* the core (``logic``, ``projection``) imports no domain, and neither do the shared modules beside it;
* agents import no domain and no experiment code;
* no import circle between modules (module-level and function-level imports alike);
* a function-level import of the package's own modules, or of anything, carries a one-line reason
  (``# lazy: ...``) on its line: they are for optional heavy dependencies and start-up time only.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "cps_lirl"

#: the domain-free modules that must not import a domain (``cps_lirl.domains.base`` is the contract itself)
CORE = ("cps_lirl.logic", "cps_lirl.projection", "cps_lirl.agents", "cps_lirl.io", "cps_lirl.errors",
        "cps_lirl.paths", "cps_lirl._jit", "cps_lirl.options", "cps_lirl.domains.base")


def module_name(path: Path) -> str:
    rel = path.relative_to(PKG.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports(path: Path) -> list[tuple[str, int, bool, str]]:
    """``(imported module, line, at function level, source line)`` for each import of the file."""
    src = path.read_text()
    lines = src.splitlines()
    tree = ast.parse(src)
    out = []
    mod = module_name(path)
    is_pkg = path.name == "__init__.py"

    def visit(node: ast.AST, nested: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and isinstance(child.test, ast.Name) and child.test.id == "TYPE_CHECKING":
                continue  # annotations only: not imported at run time
            inner = nested or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, ast.Import):
                for a in child.names:
                    out.append((a.name, child.lineno, nested, lines[child.lineno - 1]))
            elif isinstance(child, ast.ImportFrom):
                if child.level:  # relative
                    base = mod.split(".")
                    base = base[: len(base) - child.level + (1 if is_pkg else 0)]
                    name = ".".join(base + ([child.module] if child.module else []))
                else:
                    name = child.module or ""
                out.append((name, child.lineno, nested, lines[child.lineno - 1]))
                for a in child.names:  # ``from cps_lirl.projection import discrete`` imports a module
                    full = f"{name}.{a.name}"
                    if (PKG.parent / (full.replace(".", "/") + ".py")).is_file():
                        out.append((full, child.lineno, nested, lines[child.lineno - 1]))
            visit(child, inner)

    visit(tree, False)
    return out


MODULES = {module_name(p): p for p in sorted(PKG.rglob("*.py"))}


def domain_of(mod: str) -> str | None:
    parts = mod.split(".")
    if len(parts) >= 3 and parts[1] == "domains" and parts[2] != "base":
        return parts[2]
    return None


def own(mod: str) -> bool:
    return mod == "cps_lirl" or mod.startswith("cps_lirl.")


def test_domains_import_no_other_domain():
    bad = []
    for mod, path in MODULES.items():
        d = domain_of(mod)
        if d is None:
            continue
        for name, line, _, _ in imports(path):
            other = domain_of(name)
            if other is not None and other != d:
                bad.append(f"{path.relative_to(PKG.parent)}:{line} imports {name}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("core", CORE)
def test_core_imports_no_domain(core):
    bad = []
    for mod, path in MODULES.items():
        if not (mod == core or mod.startswith(core + ".")):
            continue
        for name, line, _, _ in imports(path):
            if domain_of(name) is not None or (core != "cps_lirl.domains.base" and name == "cps_lirl.domains.base"):
                bad.append(f"{path.relative_to(PKG.parent)}:{line} imports {name}")
    assert not bad, "\n".join(bad)


def test_agents_import_no_experiment_code():
    bad = []
    for mod, path in MODULES.items():
        if not mod.startswith("cps_lirl.agents"):
            continue
        for name, line, _, _ in imports(path):
            if name.startswith(("cps_lirl.experiments", "cps_lirl.domains", "cps_lirl.cli", "cps_lirl.registry")):
                bad.append(f"{path.relative_to(PKG.parent)}:{line} imports {name}")
    assert not bad, "\n".join(bad)


def test_function_level_imports_say_why():
    bad = []
    for mod, path in MODULES.items():
        for name, line, nested, text in imports(path):
            if nested and "# lazy:" not in text:
                bad.append(f"{path.relative_to(PKG.parent)}:{line} imports {name} inside a function without "
                           f"'# lazy: <reason>'")
    assert not bad, "\n".join(bad)


def test_no_import_circle():
    graph: dict[str, set[str]] = {m: set() for m in MODULES}
    for mod, path in MODULES.items():
        for name, _, _, _ in imports(path):
            if own(name) and name in MODULES and name != mod:
                graph[mod].add(name)
    # a package imports its own submodules through its __init__ only by design; a circle is a back edge
    seen: dict[str, int] = {}
    stack: list[str] = []
    circles: list[str] = []

    def dfs(m: str) -> None:
        seen[m] = 1
        stack.append(m)
        for n in sorted(graph[m]):
            if seen.get(n) == 1:
                if not m.startswith(n + ".") and not n.startswith(m + "."):  # a package and its own module
                    circles.append(" -> ".join(stack[stack.index(n):] + [n]))
            elif n not in seen:
                dfs(n)
        stack.pop()
        seen[m] = 2

    for m in sorted(graph):
        if m not in seen:
            dfs(m)
    assert not circles, "\n".join(circles)
