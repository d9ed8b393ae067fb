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
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


# The real Popen: the quick-loop guard below patches subprocess.Popen while an unmarked test
# runs, and a prebuild thread (below) must not be judged by the foreground test's marks.
_REAL_POPEN = subprocess.Popen
_background: set[subprocess.Popen] = set()  # a prebuild thread's running commands


def capture(cmd: list[str], cwd: Path | None = None, timeout: float = 1800) -> subprocess.CompletedProcess:
    """subprocess.run(cmd, capture_output=True, text=True); from a prebuild thread, at nice 10
    through the real Popen, so that it takes only the CPU the foreground tests leave."""
    if threading.current_thread() is threading.main_thread():
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    # `nice` rather than preexec_fn, which is not safe to use in a process with threads
    niced = ["nice", "-n", "10", *map(str, cmd)] if shutil.which("nice") else cmd
    with _REAL_POPEN(niced, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as proc:
        _background.add(proc)
        try:
            out, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            raise
        finally:
            _background.discard(proc)
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)


def run(cmd: list[str], cwd: Path | None = None, timeout: float = 1800) -> subprocess.CompletedProcess:
    """Run a command; on failure, fail the test with its full output."""
    proc = capture(cmd, cwd=cwd, timeout=timeout)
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


def build_cpp_tests() -> Path:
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


def build_installed_examples() -> Path:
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


def _cmake() -> str | None:
    exe = shutil.which("cmake")
    if exe:
        return exe
    try:
        import cmake  # the PyPI wheel

        return str(Path(cmake.CMAKE_BIN_DIR) / "cmake")
    except ImportError:
        return None


def has_pinocchio() -> bool:
    try:
        import pinocchio  # noqa: F401
    except ImportError:
        return False
    return True


def build_bench() -> Path:
    """The benchmarks' smoke build (tests/test_bench.py says why -O1); returns its bench/ folder."""
    build = ROOT / "build" / "pytest-bench"
    cmake = _cmake()
    if cmake is None:
        pytest.skip("no cmake to build bench/")
    pinocchio = (
        "AUTO" if has_pinocchio() and os.environ.get("FUZZYARM_TEST_BENCH_PINOCCHIO") != "0" else "OFF"
    )
    args = [
        cmake,
        "-S",
        str(ROOT),
        "-B",
        str(build),
        "-DCMAKE_BUILD_TYPE=Release",
        "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG",  # a smoke build: see test_bench's docstring
        "-DFUZZYARM_BUILD_BENCH=ON",
        "-DFUZZYARM_BUILD_TESTS=OFF",
        f"-DFUZZYARM_BENCH_PINOCCHIO={pinocchio}",
        f"-DPython_EXECUTABLE={sys.executable}",
    ]
    if shutil.which("ninja") and not (build / "CMakeCache.txt").exists():
        args += ["-G", "Ninja"]
    conf = capture(args)
    assert conf.returncode == 0, conf.stdout + conf.stderr
    if "Google Benchmark was not found" in conf.stdout + conf.stderr:
        pytest.skip("Google Benchmark is not installed (Debian: libbenchmark-dev)")
    b = capture([cmake, "--build", str(build), "--parallel", str(build_jobs())])
    assert b.returncode == 0, b.stdout[-5000:] + b.stderr[-5000:]
    return build / "bench"


# Builds the slow tests need, made by one background thread while the foreground runs other
# tests (serial runs: `pytest -n` workers build on their own cores). The foreground's tests use
# one core most of the time (Python, the fuzzers, QEMU), and the thread's compilers run at nice
# 10, so they take what is left; a test that needs a build waits for it (or makes it itself when
# it was not started). The files that wait for one run last (pytest_collection_modifyitems).
_PREBUILD_FIXTURES = {"cpp_build": "cpp", "installed_examples": "examples", "bench_dir": "bench"}
_prebuilds: dict[str, Future] = {}


def _builders() -> dict[str, Callable[[], Path]]:
    return {"cpp": build_cpp_tests, "examples": build_installed_examples, "bench": build_bench}


def prebuilt(name: str) -> Path:
    """The result of the build `name` ("cpp", "examples", "bench"): from the background thread
    if it was started, else made now. A build's failure or skip is the waiting test's."""
    future = _prebuilds.get(name)
    return future.result() if future is not None else _builders()[name]()


def _builds_of(item) -> list[str]:
    return [_PREBUILD_FIXTURES[f] for f in getattr(item, "fixturenames", ()) if f in _PREBUILD_FIXTURES]


def _start_prebuilds(items) -> bool:
    """Starts the builds the collected tests need in the background; whether they run there."""
    if _prebuilds or os.environ.get("PYTEST_XDIST_WORKER") or os.environ.get("FUZZYARM_PREBUILD") == "0":
        return bool(_prebuilds)
    wanted = {name for item in items for name in _builds_of(item)}
    if not wanted:
        return False  # the quick loop builds nothing
    pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="fuzzyarm-prebuild")
    for name, build in _builders().items():
        if name in wanted:
            _prebuilds[name] = pool.submit(build)
    pool.shutdown(wait=False)
    return True


@pytest.fixture(scope="session")
def cpp_build() -> Path:
    """The C++ tests' build folder (build_cpp_tests)."""
    return prebuilt("cpp")


@pytest.fixture(scope="session")
def installed_examples() -> Path:
    """The examples built against the installed package (build_installed_examples)."""
    return prebuilt("examples")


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
# workers in this order, so no long file starts last while the other worker idles. Serially,
# the files that wait for a background build (_PREBUILD_FIXTURES) go last instead.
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


def pytest_unconfigure(config) -> None:
    # A session that ends early (Ctrl-C, -x) does not wait for a build nobody needs any more.
    for proc in list(_background):
        proc.kill()


@pytest.hookimpl(trylast=True)  # after -m / -k deselection: the quick loop starts no build
def pytest_collection_modifyitems(config, items) -> None:
    def module_of(item) -> str:
        return item.module.__name__.rsplit(".", 1)[-1]

    prebuilding = _start_prebuilds(items)
    queue = list(_builders())
    waits: dict[str, int] = {}  # serially, the files that wait for a background build go last
    for item in items:
        for name in _builds_of(item) if prebuilding else ():
            waits[module_of(item)] = min(waits.get(module_of(item), len(queue)), queue.index(name))
    rank: dict[str, tuple[int, int]] = {}
    for item in items:  # a module ranks as its slowest test, so its tests stay together
        module = module_of(item)
        if module in waits:
            r = (3, waits[module])
        elif module in _LONGEST_FIRST:
            r = (0, _LONGEST_FIRST.index(module))
        else:
            r = (1 if item.get_closest_marker("slow") else 2, 0)
        rank[module] = min(rank.get(module, r), r)
    items.sort(key=lambda item: rank[module_of(item)])  # stable: files keep their order within a rank
