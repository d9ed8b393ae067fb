"""Shared fixtures: a CMake build of the C++ tree (tests, examples), made once per session."""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import shlex
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def run(cmd: list[str], cwd: Path | None = None, timeout: float = 1800) -> subprocess.CompletedProcess:
    """Run a command; on failure, fail the test with its full output."""
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        pytest.fail(
            f"command failed ({proc.returncode}): {' '.join(map(str, cmd))}\n"
            f"--- stdout\n{proc.stdout[-20000:]}\n--- stderr\n{proc.stderr[-20000:]}"
        )
    return proc


def cmake_configure_args() -> list[str]:
    args = [f"-DPython_EXECUTABLE={sys.executable}"]
    if shutil.which("ninja"):
        args += ["-G", "Ninja"]
    return args


def build_jobs() -> int:
    """Compile jobs for one build: the cores shared among pytest-xdist's workers (at least 2).

    On 2 cores with 2 workers each build runs 2 jobs, so a build alone uses both cores and two
    builds at once oversubscribe them only twice; on many cores, many workers do not each start
    a job per core (a sanitizer compile takes up to 3 GB)."""
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    return max(2, (os.cpu_count() or 2) // max(1, workers))


@contextlib.contextmanager
def build_lock(build: Path) -> Iterator[None]:
    """Hold a lock on a build folder: tests of two pytest-xdist workers that need the same build
    (the fuzzylite oracle serves two modules) build it once, the second finding it up to date."""
    build.parent.mkdir(parents=True, exist_ok=True)
    with open(build.parent / f".{build.name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


@pytest.fixture(scope="session")
def cpp_build() -> Path:
    """Configure and build the C++ tests (with -Werror, as CI does); returns the build folder."""
    build = ROOT / "build" / "pytest-cpp"
    with build_lock(build):
        run(
            [
                "cmake",
                "-S",
                str(ROOT),
                "-B",
                str(build),
                "-DCMAKE_BUILD_TYPE=Release",
                "-DFUZZYARM_BUILD_TESTS=ON",
                "-DFUZZYARM_WERROR=ON",
                *cmake_configure_args(),
            ]
        )
        run(["cmake", "--build", str(build), "--parallel", str(build_jobs())])
    return build


@pytest.fixture(scope="session")
def installed_examples() -> Path:
    """`cmake --install` of the library into a prefix, then examples/ built against it with
    find_package, as a user's project would; returns the examples' build folder (test_cpp runs
    every example, test_realtime drives realtime_loop; locked, so two workers build it once)."""
    root = ROOT / "build" / "pytest-examples"
    build, prefix, app = root / "build", root / "prefix", root / "app"
    with build_lock(root):
        run(
            [
                "cmake",
                "-S",
                str(ROOT),
                "-B",
                str(build),
                "-DFUZZYARM_BUILD_TESTS=OFF",
                *cmake_configure_args(),
            ]
        )
        run(["cmake", "--install", str(build), "--prefix", str(prefix)])
        assert (prefix / "include" / "fuzzyarm" / "core" / "result.hpp").exists()
        # The consumer finds Eigen where the library did (system or cmeel prefix).
        found = re.search(r"Eigen3_DIR:PATH=(.*)", (build / "CMakeCache.txt").read_text())
        assert found, "no Eigen3_DIR in the library's CMake cache"
        run(
            [
                "cmake",
                "-S",
                str(ROOT / "examples"),
                "-B",
                str(app),
                f"-DCMAKE_PREFIX_PATH={prefix}",
                f"-DEigen3_DIR={found.group(1)}",
                "-DCMAKE_BUILD_TYPE=Release",
                *cmake_configure_args(),
            ]
        )
        run(["cmake", "--build", str(app), "--parallel", str(build_jobs())])
    return app


# What the quick loop (`pytest -m "not slow"`) must not start: compilers and build tools, QEMU,
# and the Python tools that build docs or check types. A test that starts one is marked slow.
_SLOW_PROGRAMS = re.compile(
    r"(c\+\+|g\+\+|gcc|cc|clang\+\+|clang|cmake|ctest|ninja|make|arm-none-eabi-.*|qemu-system-.*)(-[0-9.]+)?"
)
_SLOW_PYTHON_MODULES = {"sphinx", "mypy", "pybind11_stubgen", "pip"}


def slow_program(args) -> str | None:
    """The program of a command line that only a slow test may start, or None."""
    argv = shlex.split(args) if isinstance(args, str) else [os.fspath(a) for a in args]
    if not argv:
        return None
    program = os.path.basename(argv[0])
    if _SLOW_PROGRAMS.fullmatch(program):
        return program
    if program.startswith("python") and "-m" in argv[:-1]:
        module = argv[argv.index("-m") + 1]
        if module.split(".")[0] in _SLOW_PYTHON_MODULES:
            return f"python -m {module}"
    return None


@pytest.fixture(autouse=True)
def _slow_work_is_marked(request, monkeypatch):
    """A test not marked slow that starts a compiler, a build, Sphinx or mypy fails, naming it."""
    if request.node.get_closest_marker("slow"):
        return

    class QuickLoopPopen(subprocess.Popen):
        def __init__(self, args, *a, **kw):
            program = slow_program(args)
            if program is not None:
                pytest.fail(
                    f"{request.node.nodeid} starts {program}: mark it @pytest.mark.slow", pytrace=False
                )
            super().__init__(args, *a, **kw)

    monkeypatch.setattr(subprocess, "Popen", QuickLoopPopen)


# The files that take longest on a 2-core machine (a sanitizer build, the C++ builds, the
# experiment), then the other slow files, then the rest: `--dist loadfile` hands files to the
# workers in this order, so no long file starts last while the other worker idles.
_LONGEST_FIRST = (
    "test_hardening",
    "test_cpp",
    "test_bench",
    "test_reproduce",
    "test_embedded",
    "test_realtime",
)


def pytest_configure(config) -> None:
    # pytest-xdist would hand out the files with the most tests first (its loadscope reorder),
    # which starts the few-test, long C++ files last: keep the order below instead.
    if hasattr(config.option, "loadscopereorder"):
        config.option.loadscopereorder = False


def pytest_collection_modifyitems(config, items) -> None:
    def module_of(item) -> str:
        return item.module.__name__.rsplit(".", 1)[-1]

    rank: dict[str, tuple[int, int]] = {}
    for item in items:  # a module ranks as its slowest test, so its tests stay together
        module = module_of(item)
        if module in _LONGEST_FIRST:
            r = (0, _LONGEST_FIRST.index(module))
        else:
            r = (1 if item.get_closest_marker("slow") else 2, 0)
        rank[module] = min(rank.get(module, r), r)
    items.sort(key=lambda item: rank[module_of(item)])  # stable: files keep their order within a rank
