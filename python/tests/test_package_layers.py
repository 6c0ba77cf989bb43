"""The package's modules are layers: the run (`_core`) and the sweep (`_sweep`) over the
CSV reader (`_csv`) and the scenario documents (`_scenario`), over the native bindings."""

import drillsim


def test_the_package_modules_import_without_circles():
    """Each module of the package imports the ones below it, none of the ones above: the
    graph of its relative imports (at any depth of the file) has no cycle."""
    import ast
    import pathlib

    package = pathlib.Path(drillsim.__file__).parent
    uses = {}
    for path in package.glob("*.py"):
        names = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                if node.module:
                    names.add(node.module.split(".")[0])
                else:
                    names.update(a.name for a in node.names)
        uses[path.stem] = {n for n in names if (package / f"{n}.py").exists()}
    uses.pop("__init__")

    def reaches(start, target, seen=()):
        return any(n == target or (n not in seen and reaches(n, target, seen + (n,))) for n in uses.get(start, ()))

    circles = sorted(m for m in uses if reaches(m, m))
    assert not circles, f"modules in an import circle: {circles} ({uses})"
