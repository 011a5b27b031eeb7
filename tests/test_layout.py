"""The import rules of the README's Layout, read from the source: they fail on the first
import against the grain."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: What each package may import of the project's others.
ALLOWED = {"fleet": set(), "networks": {"fleet"}, "experiments": {"fleet", "networks"}}
#: Where SUMO's own Python packages may be imported.
SUMO_HOMES = {"sumolib": ("networks/",), "libsumo": ("networks/", "fleet/traffic/", "benchmarks/")}


def imports(file: Path) -> set[str]:
    """Every top-level package a module imports, wherever in it (functions too)."""
    found = set()
    for node in ast.walk(ast.parse(file.read_text(), str(file))):
        if isinstance(node, ast.Import):
            found |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found


def sources(*folders):
    return [f for folder in folders for f in sorted((ROOT / folder).rglob("*.py"))]


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_packages_import_only_those_below_them(package):
    others = set(ALLOWED) - {package}
    for file in sources(package):
        wrong = (imports(file) & others) - ALLOWED[package]
        assert not wrong, f"{file.relative_to(ROOT)} imports {sorted(wrong)}"


@pytest.mark.parametrize("module", sorted(SUMO_HOMES))
def test_sumo_packages_stay_where_the_layout_says(module):
    for file in sources("fleet", "networks", "experiments", "benchmarks"):
        where = file.relative_to(ROOT).as_posix()
        if module in imports(file):
            assert where.startswith(SUMO_HOMES[module]), f"{where} imports {module}"


def test_no_sys_path_manipulation_outside_tests():
    for file in sources("fleet", "networks", "experiments", "benchmarks"):
        for node in ast.walk(ast.parse(file.read_text())):
            if isinstance(node, ast.Attribute) and node.attr == "path":
                assert not (isinstance(node.value, ast.Name) and node.value.id == "sys"), file


def test_the_fleet_below_the_coupling_never_imports_it():
    """``fleet/traffic`` is composed above :class:`fleet.fleet.Fleet` (issue 24): no other
    module of ``fleet`` imports it, lazily or not."""
    for file in sources("fleet"):
        if "traffic" in file.relative_to(ROOT / "fleet").parts:
            continue
        names = set()
        for node in ast.walk(ast.parse(file.read_text(), str(file))):
            if isinstance(node, ast.Import):
                names |= {alias.name for alias in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module:
                names.add(node.module)
        assert not any(name.startswith("fleet.traffic") for name in names), file.relative_to(ROOT)


#: The tests of ``fleet``'s per-vehicle modules: they import nothing from ``experiments``.
FLEET_TESTS = ("test_agent", "test_fleet", "test_localizer", "test_metrics", "test_path", "test_speed",
               "test_steering", "test_vehicle", "test_nmea")  # fmt: skip


@pytest.mark.parametrize("name", FLEET_TESTS)
def test_the_fleets_tests_import_no_experiment(name):
    file = ROOT / "tests" / f"{name}.py"
    assert "experiments" not in imports(file), f"{file.name} imports experiments"
