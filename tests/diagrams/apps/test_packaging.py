"""Packaging: every package the code imports is declared in pyproject.toml, a non-editable `pip install .` into a
fresh venv runs from another directory, finding prolog/, models/ and the report pages' templates as package data,
and that package data holds no test harness."""

import ast
import fnmatch
import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
CODE = ("diagrams", "systems", "models")
FIRST_PARTY = {"diagrams", "systems", "models", "prolog", "tooluse"}
NOT_THE_SOURCE = shutil.ignore_patterns(".venv", ".git", "runs", "build", "*.egg-info", "__pycache__",
                                        ".pytest_cache", ".ruff_cache", "tests")


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def imported_top_level_modules() -> set[str]:
    modules = set()
    for folder in CODE:
        for path in (ROOT / folder).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text(), str(path))):
                if isinstance(node, ast.Import):
                    modules |= {alias.name.split(".")[0] for alias in node.names}
                elif isinstance(node, ast.ImportFrom) and node.level == 0:
                    modules.add(node.module.split(".")[0])
    return modules - set(sys.stdlib_module_names) - FIRST_PARTY


def test_every_imported_package_is_declared():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    declared = {canonical(re.match(r"[A-Za-z0-9_.-]+", r).group()) for r in project["dependencies"]}
    providers = importlib.metadata.packages_distributions()
    modules = imported_top_level_modules()
    assert {"pydrake", "cv2", "numpy", "matplotlib", "pyswip"} <= modules  # the scan sees the imports
    undeclared = {m: providers.get(m) for m in modules
                  if not any(canonical(d) in declared for d in providers.get(m, []))}
    assert not undeclared, f"imported but not declared in pyproject.toml: {undeclared}"


USE_MODULE = re.compile(r"use_module\((\w+)[,)]")  # a module of the same folder: use_module(world, [...])


def prolog_modules_the_package_loads() -> set[str]:
    """The modules of prolog/ that the package loads: those the Python code names (a file name, a module name as
    load_project_file takes it, or module:predicate as the engine calls it), and those their use_module/1,2
    directives load, and so on."""
    modules = {path.stem for path in (ROOT / "prolog").glob("*.pl")}
    named = set()
    for folder in ("diagrams", "systems"):
        for path in (ROOT / folder).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text(), str(path))):
                if isinstance(node, ast.Constant) and isinstance(node.value, str):
                    named.add(node.value.removesuffix(".pl"))
                    named.add(node.value.partition(":")[0])
    loaded, new = set(), modules & named
    while new:
        loaded |= new
        used = {m for name in new for m in USE_MODULE.findall((ROOT / "prolog" / f"{name}.pl").read_text())}
        new = (used & modules) - loaded
    return loaded


def test_the_prolog_package_data_holds_no_test_harness():
    # A module of prolog/ that only the tests load is a test harness (tests/prolog/ holds them); the plunit files
    # stay beside their modules for `make plunit` and are not installed.
    unloaded = {path.stem for path in (ROOT / "prolog").glob("*.pl")} - prolog_modules_the_package_loads()
    assert not unloaded, f"prolog/ ships modules that nothing in the package loads: {sorted(unloaded)}"
    assert {"world", "learner", "version_space", "subsumption", "hg_search", "prolog_engine"} \
        <= prolog_modules_the_package_loads()  # the scan sees Python's names and the use_module directives
    patterns = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    assert not any(fnmatch.fnmatch("module.plt", pattern) for pattern in patterns["tooluse.prolog"])


def test_a_non_editable_install_runs_from_another_directory(tmp_path):
    source = tmp_path / "source"
    shutil.copytree(ROOT, source, ignore=NOT_THE_SOURCE)  # so that the build leaves nothing in the work tree
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    # The dependencies (drake, ray, ...) are this venv's, added by path, so nothing large is downloaded; a .pth
    # line adds a folder without reading the .pth files in it, so the editable install's finder stays out.
    site = Path(subprocess.run([str(venv / "bin" / "python"), "-c", "import sysconfig; print(sysconfig.get_paths()"
                                "['purelib'])"], capture_output=True, text=True, check=True).stdout.strip())
    (site / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    install = subprocess.run([str(venv / "bin" / "pip"), "install", "-q", str(source)], capture_output=True,
                             text=True, env=env, timeout=600)
    assert install.returncode == 0, install.stderr
    shutil.rmtree(source)  # the installed copy must stand alone
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()

    def tooluse(*args):
        return subprocess.run([str(venv / "bin" / "tooluse"), *args], capture_output=True, text=True, cwd=elsewhere,
                              env=env, timeout=300)

    help_text = tooluse("--help")
    assert help_text.returncode == 0 and "simulate" in help_text.stdout
    hold = tooluse("simulate", "--hold", "--duration", "0.5")
    assert hold.returncode == 0, hold.stderr
    assert "simulated 0.5 s" in hold.stdout
    # The report pages' templates are package data too.
    design = elsewhere / "design"
    shutil.copytree(ROOT / "tests" / "diagrams" / "apps" / "data" / "design", design)
    report = tooluse("report", str(design))
    assert report.returncode == 0, report.stderr
    assert "The constraints of the design problem" in (design / "report.html").read_text()
    where = subprocess.run([str(venv / "bin" / "python"), "-c", "import diagrams.scenario as s, systems.prolog_engine "
                            "as p; print(s.MODELS_DIR); print(p.PROLOG_DIR)"], capture_output=True, text=True,
                           cwd=elsewhere, env=env, check=True).stdout.split()
    assert all(Path(p).is_relative_to(site) for p in where), where
    installed = sorted(path.name for path in Path(where[1]).iterdir() if path.suffix in (".pl", ".plt"))
    assert installed == sorted(path.name for path in (ROOT / "prolog").glob("*.pl"))
