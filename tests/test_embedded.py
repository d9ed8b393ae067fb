"""Cortex-M firmware (examples/firmware) under QEMU against the host: fixed point bit for bit,
float within 1e-5 relative; no allocator and (Cortex-M0) no soft-float helper linked.

Needs arm-none-eabi-gcc (+ newlib) and qemu-system-arm; skipped only where they are absent
(.ci/run installs them)."""

from __future__ import annotations

import os
import re
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, build_jobs, run

FW = ROOT / "examples" / "firmware"
TOOLS = [
    "arm-none-eabi-g++",
    "arm-none-eabi-gcc",
    "arm-none-eabi-nm",
    "arm-none-eabi-size",
    "qemu-system-arm",
]
missing = [t for t in TOOLS if shutil.which(t) is None]
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(bool(missing), reason=f"not installed: {', '.join(missing)}"),
]

# (FUZZYARM_ARM_CPU, QEMU machine, runs the float controller)
BUILDS = {"cortex-m0": ("microbit", False), "cortex-m4f": ("mps2-an386", True)}

ALLOCATOR = re.compile(
    r"^(malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|_Znwj|_Znaj|_Znwjm?|_ZnwjRKSt9nothrow_t)$"
)
# ARM EABI and generic libgcc soft-float routines (single and double precision).
SOFT_FLOAT = re.compile(
    r"^(__aeabi_(f|d|cf|cd)\w+|__aeabi_u?[il]2[fd]|__(add|sub|mul|div|neg)[sd]f3|__(extendsfdf2|truncdfsf2)"
    r"|__fix(uns)?[sd]f[sd]i|__float(un)?[sd]i[sd]f|__(eq|ne|lt|le|gt|ge|un|cmp)[sd]f2)$"
)


def eigen_include() -> list[str]:
    for d in ("/usr/include/eigen3", "/usr/local/include/eigen3"):
        if Path(d, "Eigen", "Core").exists():
            return [f"-I{d}"]
    proc = subprocess.run(["pkg-config", "--cflags", "eigen3"], capture_output=True, text=True)
    if proc.returncode == 0:
        return proc.stdout.split()
    pytest.fail("Eigen headers not found (libeigen3-dev)")


@pytest.fixture(scope="module")
def host_reference(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("fw-host") / "host_reference"
    cxx = os.environ.get("CXX", "c++")
    run(
        [
            cxx,
            "-std=c++17",
            "-O2",
            "-ffp-contract=off",
            "-fno-exceptions",
            "-fno-rtti",
            "-Wall",
            "-Wextra",
            f"-I{ROOT / 'cpp' / 'include'}",
            *eigen_include(),
            str(FW / "host_reference.cpp"),
            "-o",
            str(out),
        ]
    )
    return out


@pytest.fixture(scope="module")
def host_lines(host_reference) -> list[str]:
    return run([str(host_reference)], timeout=120).stdout.splitlines()


@pytest.fixture(scope="module")
def firmware(tmp_path_factory) -> dict[str, Path]:
    base = tmp_path_factory.mktemp("fw")
    elfs = {}
    for cpu in BUILDS:
        build = base / cpu
        args = ["-G", "Ninja"] if shutil.which("ninja") else []
        run(
            [
                "cmake",
                "-S",
                str(FW),
                "-B",
                str(build),
                *args,
                "-DCMAKE_BUILD_TYPE=MinSizeRel",
                f"-DCMAKE_TOOLCHAIN_FILE={ROOT / 'cmake' / 'arm-none-eabi.cmake'}",
                f"-DFUZZYARM_ARM_CPU={cpu}",
            ]
        )
        run(["cmake", "--build", str(build), "--parallel", str(build_jobs())])
        elfs[cpu] = build / "fuzzyarm_fw.elf"
    return elfs


def qemu(elf: Path, machine: str) -> list[str]:
    proc = subprocess.run(
        ["qemu-system-arm", "-M", machine, "-semihosting", "-nographic", "-kernel", str(elf)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, (
        f"firmware exit {proc.returncode}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    )
    lines = proc.stdout.replace("\r", "").splitlines()
    assert lines and lines[-1] == "done", proc.stdout[-3000:]
    return lines


def as_float(hex_bits: str) -> float:
    return struct.unpack(">f", bytes.fromhex(hex_bits))[0]


def test_generated_headers_are_current(host_reference, tmp_path):
    """The committed tables equal what header_source writes from today's built-in systems."""
    run([str(host_reference), "--headers", str(tmp_path)])
    for name in ("pd49_fixed.hpp", "pd7_fixed.hpp", "pd7_float.hpp", "basis_fixed.hpp"):
        assert (tmp_path / name).read_text() == (FW / "generated" / name).read_text(), (
            f"examples/firmware/generated/{name} is stale: regenerate with host_reference --headers examples/firmware/generated"
        )


def test_the_ur5_model_header_is_current():
    """The committed model header equals what models.to_header writes from the shipped UR5 URDF."""
    from fuzzyarm import models

    assert models.to_header(models.ur5(), "ur5_model") == (FW / "generated" / "ur5_model.hpp").read_text(), (
        "examples/firmware/generated/ur5_model.hpp is stale: write it again with "
        "fuzzyarm.models.to_header(fuzzyarm.models.ur5(), 'ur5_model')"
    )


@pytest.mark.parametrize("cpu", list(BUILDS))
def test_firmware_matches_host(cpu, firmware, host_lines):
    machine, with_controller = BUILDS[cpu]
    lines = qemu(firmware[cpu], machine)
    stack = [l for l in lines if l.startswith("stack ")]
    print(f"{cpu}: " + "; ".join(stack))
    got_fz = [l for l in lines if l.startswith("fz")]
    want_fz = [l for l in host_lines if l.startswith("fz")]
    assert len(want_fz) == 128 and got_fz == want_fz  # Q16.16: bit for bit
    # The basis expansion from its generated header (eqs. 27-28), bit for bit too; its firing
    # counts span 1 (on grid points and clamped corners) to 8 (2^3).
    got_basis = [l for l in lines if l.startswith("basis")]
    want_basis = [l for l in host_lines if l.startswith("basis")]
    assert len(want_basis) == 64 and got_basis == want_basis
    assert {int(l.split()[-1]) for l in want_basis} >= {1, 8}
    got_ctl = [l.split() for l in lines if l.startswith("ctl")]
    want_ctl = [l.split() for l in host_lines if l.startswith("ctl")]
    if not with_controller:
        assert got_ctl == []
        return
    assert len(got_ctl) == len(want_ctl) == 21
    worst = 0.0
    for g, w in zip(got_ctl, want_ctl):
        assert g[:2] == w[:2] and g[-1] == w[-1] == "0"  # same step index, no fault
        for hg, hw in zip(g[2:-1], w[2:-1]):
            a, b = as_float(hg), as_float(hw)
            rel = abs(a - b) / abs(b) if b != 0 else abs(a)
            worst = max(worst, rel)
            assert rel <= 1e-5, f"step {g[1]}: firmware {a!r} vs host {b!r}"
    print(f"{cpu}: controller worst relative difference {worst:.3g}")
    # The UR5 from its generated model header (a URDF arm, no parser on the target): torques
    # and joint angles of 21 samples against the host, relative to each column's scale.
    got_ur5 = [l.split() for l in lines if l.startswith("ur5")]
    want_ur5 = [l.split() for l in host_lines if l.startswith("ur5")]
    assert len(got_ur5) == len(want_ur5) == 21
    got = np.array([[as_float(h) for h in g[2:-1]] for g in got_ur5])
    want = np.array([[as_float(h) for h in w[2:-1]] for w in want_ur5])
    assert [g[1] for g in got_ur5] == [w[1] for w in want_ur5] and all(g[-1] == "0" for g in got_ur5)
    scale = np.maximum(np.abs(want).max(axis=0), 1e-3)
    worst_ur5 = float((np.abs(got - want) / scale).max())
    print(f"{cpu}: UR5 controller worst difference {worst_ur5:.3g} of each column's scale")
    assert worst_ur5 <= 1e-4
    assert np.abs(want[-1, 6:] - want[0, 6:]).max() > 0.01  # the arm moved


@pytest.mark.parametrize("cpu", list(BUILDS))
def test_no_heap_and_no_soft_float_on_m0(cpu, firmware):
    elf = firmware[cpu]
    symbols = run(["arm-none-eabi-nm", "--defined-only", str(elf)]).stdout.split("\n")
    names = {line.split()[-1] for line in symbols if line.strip()}
    assert not sorted(n for n in names if ALLOCATOR.match(n)), "an allocator is linked"
    soft = sorted(n for n in names if SOFT_FLOAT.match(n))
    if cpu == "cortex-m0":
        assert soft == [], f"soft-float helpers linked on the Cortex-M0: {soft}"
    size = run(["arm-none-eabi-size", str(elf)]).stdout.splitlines()[-1].split()
    print(f"{cpu}: text={size[0]} data={size[1]} bss={size[2]}; soft-float helpers: {len(soft)}")


def _readme_row(label: str) -> list[int]:
    """The numbers of docs/embedded.md's size table row that starts with `label` ("1,080 B" -> 1080)."""
    page = (ROOT / "docs" / "embedded.md").read_text()
    row = next(line for line in page.splitlines() if line.startswith(f"| {label} "))
    cells = row.split("|")[2:-1]  # text, data, bss, stack
    return [int(n.replace(",", "")) for cell in cells for n in re.findall(r"\d[\d,]*(?= B|$)", cell.strip())]


def test_the_readme_quotes_the_sizes_and_stack_of_this_build(firmware):
    """docs/embedded.md's table is what arm-none-eabi-size and the painted stack give for this tree."""
    measured = {}
    for cpu, (machine, _) in BUILDS.items():
        text, data, bss = (
            int(v) for v in run(["arm-none-eabi-size", str(firmware[cpu])]).stdout.split("\n")[1].split()[:3]
        )
        stack = {
            l.rsplit(" ", 1)[0]: int(l.rsplit(" ", 1)[1])
            for l in qemu(firmware[cpu], machine)
            if l.startswith("stack ")
        }
        measured[cpu] = (text, data, bss, stack)
    m0, m4 = measured["cortex-m0"], measured["cortex-m4f"]
    print(measured)
    assert _readme_row("Cortex-M0 (fixed-point fuzzy)") == [*m0[:3], m0[3]["stack fuzzy49_evaluate"]]
    assert _readme_row("Cortex-M4F (fuzzy + `FuzzyPDGravity` on the Pelican and on the UR5)") == [
        *m4[:3],
        m4[3]["stack control_step"],
        m4[3]["stack control_step ur5"],
    ]
