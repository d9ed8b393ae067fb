"""The package's layout: the library never imports the paper's experiments, and the old import
paths of the modules that moved keep working for one release, each with a DeprecationWarning."""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
import warnings
from pathlib import Path

import fuzzyarm
import pytest
from fuzzyarm import _deprecated

SOURCE = Path(__file__).resolve().parents[1] / "python" / "fuzzyarm"
# What is not the library: the experiments, the command line, and the shims of moved modules.
NOT_LIBRARY = {"experiments", "commands", "cli", "__main__", "_deprecated"} | {
    old.split(".")[1] for old in _deprecated.MOVED_MODULES
}
FORBIDDEN = ("fuzzyarm.experiments", "fuzzyarm.cli", "fuzzyarm.commands", *_deprecated.MOVED_MODULES)


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(SOURCE).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["fuzzyarm", *parts])


def _library_files() -> list:
    out = []
    for path in sorted(SOURCE.rglob("*.py")):
        top = path.relative_to(SOURCE).parts[0].removesuffix(".py")
        if top not in NOT_LIBRARY:
            out.append(path)
    return out


def _imports(path: Path) -> list:
    """(line, absolute module name) of every import in a file, functions' bodies included."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            out.append((node.lineno, module))
            out += [(node.lineno, f"{module}.{alias.name}") for alias in node.names]  # from . import x
    return out


def test_the_walk_sees_the_library_and_resolves_relative_imports():
    files = {_module_name(p) for p in _library_files()}
    assert {
        "fuzzyarm.models.urdf_in",
        "fuzzyarm.tuning.problem",
        "fuzzyarm.sim.mujoco",
        "fuzzyarm.control",
    } <= files
    assert not any(f.startswith("fuzzyarm.experiments") for f in files)
    # the experiments do import the library: the walk must see that, or it sees nothing
    steps = _imports(SOURCE / "experiments" / "steps.py")
    assert any(m == "fuzzyarm.sim" for _, m in steps)
    assert any(m == "fuzzyarm.experiments.gains" for _, m in steps)


def test_the_library_never_imports_the_experiments():
    bad = [
        f"{path.relative_to(SOURCE)}:{line}: imports {module}"
        for path in _library_files()
        for line, module in _imports(path)
        if any(module == f or module.startswith(f + ".") for f in FORBIDDEN)
    ]
    assert not bad, "the library imports the experiments or the CLI:\n" + "\n".join(bad)


def test_importing_every_library_module_loads_no_experiment():
    names = sorted(
        _module_name(p) for p in _library_files() if "mujoco" not in p.name and "ros2" not in p.name
    )
    code = (
        "import importlib, sys\n"
        f"for n in {names!r}: importlib.import_module(n)\n"
        "print(sorted(m for m in sys.modules if m.startswith(('fuzzyarm.experiments', 'fuzzyarm.cli'))))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


@pytest.mark.parametrize("old", sorted(_deprecated.MOVED_MODULES))
def test_an_old_module_path_warns_and_is_the_new_module(old):
    if old == "fuzzyarm.mujoco":
        pytest.importorskip("mujoco")
    new = importlib.import_module(_deprecated.MOVED_MODULES[old])
    code = (
        "import warnings, importlib\n"
        "warnings.simplefilter('error')\n"
        "try:\n"
        f"    importlib.import_module({old!r})\n"
        "except DeprecationWarning as w:\n"
        "    print(w)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert f"{old} is deprecated" in out and _deprecated.MOVED_MODULES[old] in out
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        assert importlib.import_module(old) is new
        attr = old.split(".")[1]
        assert getattr(fuzzyarm, attr) is new


def test_the_pelican_problem_moved_with_a_warning():
    from fuzzyarm import tuning
    from fuzzyarm.experiments import steps

    with pytest.warns(DeprecationWarning, match="fuzzyarm.experiments.steps.tuning_problem"):
        old = tuning.pelican_problem(seeds=(1,), duration=0.5)
    assert old == steps.tuning_problem(seeds=(1,), duration=0.5)


def test_the_changelog_lists_every_moved_path():
    text = (Path(__file__).resolve().parents[1] / "CHANGELOG.md").read_text()
    for old, new in _deprecated.MOVED_MODULES.items():
        assert f"`{old}` -> `{new}`" in text, old
    assert "`fuzzyarm.tuning.pelican_problem` -> `fuzzyarm.experiments.steps.tuning_problem`" in text


def test_the_experiment_s_run_is_no_longer_a_second_case():
    from fuzzyarm import tuning
    from fuzzyarm.experiments import steps

    assert steps.Run is not tuning.Case
    with pytest.warns(DeprecationWarning, match=r"steps\.Case is deprecated.*steps\.Run"):
        assert steps.Case is steps.Run
