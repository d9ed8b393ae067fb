"""Host hardening: the C++ tests under ASan+UBSan, the thread tests under ThreadSanitizer, the
10^7-step soak, and timed fuzzing of the .fis readers (libFuzzer on C++, atheris on Python).
Any sanitizer report, crash, hang or leak fails. Knobs (environment):
  FUZZYARM_FUZZ_SECONDS (60)        time per fuzzer
  FUZZYARM_SOAK_STEPS (10000000)    soak length
  FUZZYARM_HARDENING_SAMPLES        adversarial samples per controller in the sanitized run (200000)
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, build_jobs, cmake_configure_args, run

pytestmark = pytest.mark.slow  # docs/DESIGN.md: what the quick loop leaves out

CORPUS = ROOT / "tests" / "fuzz" / "corpus" / "fis"
FUZZ_SECONDS = int(os.environ.get("FUZZYARM_FUZZ_SECONDS", "60"))
SOAK_STEPS = os.environ.get("FUZZYARM_SOAK_STEPS", "10000000")
# A fixed seed keeps CI reproducible; set FUZZYARM_FUZZ_SEED=0 for a random one (deeper runs).
FUZZ_SEED = int(os.environ.get("FUZZYARM_FUZZ_SEED", "20261213"))
SANITIZER_REPORT = (
    "ERROR: AddressSanitizer",
    "ERROR: LeakSanitizer",
    "runtime error:",
    "WARNING: ThreadSanitizer",
    "ERROR: libFuzzer",
    "SUMMARY: UndefinedBehaviorSanitizer",
)


def eigen_include() -> list[str]:
    for d in ("/usr/include/eigen3", "/usr/local/include/eigen3"):
        if Path(d, "Eigen", "Core").exists():
            return ["-isystem", d]
    pytest.skip("Eigen headers not found")


def compiler_supports(cxx: str, flags: list[str], tmp: Path) -> bool:
    src = tmp / "probe.cpp"
    src.write_text("int main() { return 0; }\n")
    proc = subprocess.run([cxx, *flags, str(src), "-o", str(tmp / "probe")], capture_output=True, text=True)
    return proc.returncode == 0


def run_clean(cmd: list[str], env_extra: dict[str, str], timeout: float) -> subprocess.CompletedProcess:
    env = dict(os.environ, **env_extra)
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    out = proc.stdout + proc.stderr
    reports = [m for m in SANITIZER_REPORT if m in out]
    if proc.returncode != 0 or reports:
        pytest.fail(f"{' '.join(cmd)} exited {proc.returncode}, reports {reports}\n{out[-20000:]}")
    return proc


SAN_ENV = {
    "ASAN_OPTIONS": "detect_leaks=1:abort_on_error=1:strict_string_checks=1",
    "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1",
    "TSAN_OPTIONS": "halt_on_error=1:second_deadlock_stack=1",
}


def test_cpp_tests_under_asan_and_ubsan():
    build = ROOT / "build" / "pytest-asan"
    run(
        [
            "cmake",
            "-S",
            str(ROOT),
            "-B",
            str(build),
            # -O1 -g1, as the sanitizers' docs advise: line tables for the reports, fewer accesses
            # optimized away than at -O2, and less than half the compile time of -O2 -g.
            "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
            "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG",
            "-DFUZZYARM_BUILD_TESTS=ON",
            "-DFUZZYARM_WERROR=ON",
            "-DFUZZYARM_SANITIZE=address,undefined",
            *cmake_configure_args(),
        ]
    )
    # the tests that need a sanitizer (cpp/tests/CMakeLists.txt says which and why)
    target = "fuzzyarm_tests_sanitized"
    run(["cmake", "--build", str(build), "--target", target, "--parallel", str(build_jobs())])
    samples = os.environ.get("FUZZYARM_HARDENING_SAMPLES", "200000")
    proc = run_clean(
        [str(build / "cpp" / "tests" / target)],
        {**SAN_ENV, "FUZZYARM_HARDENING_SAMPLES": samples},
        timeout=1800,
    )
    print(proc.stdout[-600:])


def test_thread_tests_under_tsan(tmp_path):
    # alloc_counter.cpp is left out: TSan's runtime replaces operator new itself (and these
    # tests count no allocations).
    cxx = shutil.which("clang++") or shutil.which("g++")
    flags = ["-fsanitize=thread", "-g", "-O1"]
    if not cxx or not compiler_supports(cxx, flags, tmp_path):
        pytest.skip("no compiler with -fsanitize=thread")
    exe = tmp_path / "threads_tsan"
    tests = ROOT / "cpp" / "tests"
    run(
        [
            cxx,
            "-std=c++17",
            *flags,
            "-fno-exceptions",
            "-fno-rtti",
            "-DDOCTEST_CONFIG_NO_EXCEPTIONS_BUT_WITH_ALL_ASSERTS",
            f"-I{ROOT / 'cpp' / 'include'}",
            *eigen_include(),
            str(tests / "main.cpp"),
            str(tests / "fuzzy_engine_double.cpp"),  # these tests evaluate double systems only
            str(tests / "test_hardening_threads.cpp"),
            str(tests / "test_sim_simulator.cpp"),
            "-o",
            str(exe),
            "-pthread",
        ],
        timeout=1800,
    )
    proc = run_clean([str(exe)], SAN_ENV, timeout=900)
    print(proc.stdout[-400:])


def test_soak(tmp_path):
    exe = tmp_path / "fuzzyarm_soak"
    cxx = os.environ.get("CXX", "c++")
    run(
        [
            cxx,
            "-std=c++17",
            "-O2",
            "-DNDEBUG",
            "-fno-exceptions",
            "-fno-rtti",
            f"-I{ROOT / 'cpp' / 'include'}",
            f"-I{ROOT / 'cpp' / 'tests'}",
            *eigen_include(),
            str(ROOT / "cpp" / "tests" / "soak.cpp"),
            str(ROOT / "cpp" / "tests" / "alloc_counter.cpp"),
            "-o",
            str(exe),
        ]
    )
    proc = run([str(exe), SOAK_STEPS], timeout=1800)
    print(proc.stdout)
    assert "soak: PASS" in proc.stdout


def test_libfuzzer_fis_reader(tmp_path):
    cxx = shutil.which("clang++")
    flags = ["-fsanitize=fuzzer,address,undefined"]
    if not cxx or not compiler_supports(cxx, ["-fsanitize=address,undefined"], tmp_path):
        pytest.skip("clang++ with libFuzzer not installed")
    exe = tmp_path / "fuzz_fis"
    run(
        [
            cxx,
            "-std=c++17",
            "-gline-tables-only",  # what the reports need, at a fraction of -g's compile time
            "-O1",
            *flags,
            "-fno-sanitize-recover=all",
            f"-I{ROOT / 'cpp' / 'include'}",
            *eigen_include(),
            str(ROOT / "tests" / "fuzz" / "fuzz_fis.cpp"),
            "-o",
            str(exe),
        ],
        timeout=1800,
    )
    seeds = sorted(CORPUS.iterdir())
    assert len(seeds) >= 5
    # Regression: every stored input (seeds and past crashes) once.
    run_clean([str(exe), *map(str, seeds)], SAN_ENV, timeout=300)
    work = tmp_path / "corpus"
    work.mkdir()
    proc = run_clean(
        [
            str(exe),
            f"-max_total_time={FUZZ_SECONDS}",
            f"-seed={FUZZ_SEED}",
            "-timeout=10",
            "-rss_limit_mb=2048",
            "-print_final_stats=1",
            f"-artifact_prefix={tmp_path}/",
            str(work),
            str(CORPUS),
        ],
        SAN_ENV,
        timeout=FUZZ_SECONDS + 300,
    )
    print("\n".join(l for l in proc.stderr.splitlines() if l.startswith("stat::") or "DONE" in l))


def test_atheris_fis_reader(tmp_path):
    pytest.importorskip("atheris")
    fuzzy = pytest.importorskip("fuzzyarm.fuzzy")
    if not hasattr(getattr(fuzzy, "System", None), "from_fis"):
        pytest.skip("fuzzyarm.fuzzy.System.from_fis is not in this build")
    work = tmp_path / "corpus"
    work.mkdir()
    proc = run_clean(
        [
            sys.executable,
            str(ROOT / "tests" / "fuzz" / "fuzz_fis_atheris.py"),
            f"-max_total_time={FUZZ_SECONDS}",
            f"-seed={FUZZ_SEED}",
            "-timeout=10",
            "-rss_limit_mb=2048",
            "-print_final_stats=1",
            f"-artifact_prefix={tmp_path}/",
            str(work),
            str(CORPUS),
        ],
        {},
        timeout=FUZZ_SECONDS + 300,
    )
    print("\n".join(l for l in proc.stderr.splitlines() if l.startswith("stat::") or "DONE" in l))
