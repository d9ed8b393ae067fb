"""Model headers: models.to_header writes C++ that rebuilds an arm with no URDF
parser. Compiled here with the host compiler: make<double>() gives the same M, G, inverse
dynamics, tool pose and Jacobian as the Python arm, bit for bit; make<float>() within float
rounding; -fno-exceptions -fno-rtti, as firmware builds. The four programs compile side by side."""

from __future__ import annotations

import os
import subprocess

import numpy as np
import pytest
from conftest import ROOT, build_jobs
from fuzzyarm import models
from test_embedded import eigen_include

PROGRAM = r"""
#include <cstdio>
#include "arm_header.hpp"

template <class S>
int dump() {
  const auto arm = fuzzyarm_generated::arm_header::make<S>();
  if (!arm) return std::printf("error %s\n", arm.error().message()), 1;
  constexpr int N = fuzzyarm_generated::arm_header::kDof;
  using V = Eigen::Matrix<S, N, 1>;
  double x;
  for (;;) {
    V q, qd, qdd;
    for (int i = 0; i < 3 * N; ++i) {
      if (std::scanf("%lf", &x) != 1) return 0;
      (i < N ? q[i] : i < 2 * N ? qd[i - N] : qdd[i - 2 * N]) = S(x);
    }
    auto put = [](const auto& m) {
      for (int r = 0; r < m.rows(); ++r)
        for (int c = 0; c < m.cols(); ++c) std::printf("%a ", double(m(r, c)));
    };
    put(arm->mass_matrix(q));
    put(arm->gravity(q));
    put(arm->inverse_dynamics(q, qd, qdd));
    put(arm->end_effector_pose(q));
    put(arm->jacobian(q));
    std::printf("\n");
  }
}

int main(int argc, char**) { return argc > 1 ? dump<float>() : dump<double>(); }
"""

ARMS = {"ur5": models.ur5, "panda": models.panda, "puma560": models.puma560, "pelican": models.pelican}


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> dict:
    """The four arms' programs, compiled side by side (build_jobs() at a time): name -> exe."""
    cxx = os.environ.get("CXX", "c++")
    pending = []
    for name, make in sorted(ARMS.items()):
        folder = tmp_path_factory.mktemp(f"model-header-{name}")
        (folder / "arm_header.hpp").write_text(models.to_header(make(), "arm_header"))
        (folder / "main.cpp").write_text(PROGRAM)
        cmd = [
            cxx,
            "-std=c++17",
            "-O3",
            "-DNDEBUG",
            "-fno-exceptions",
            "-fno-rtti",
            "-Wall",
            "-Wextra",
            "-Werror",
            f"-I{ROOT / 'cpp' / 'include'}",
            f"-I{folder}",
            *eigen_include(),
            str(folder / "main.cpp"),
            "-o",
            str(folder / "dump"),
        ]
        pending.append((name, folder / "dump", cmd))
    exes, running = {}, []
    while pending or running:
        while pending and len(running) < build_jobs():
            name, exe, cmd = pending.pop(0)
            proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            running.append((name, exe, cmd, proc))
        name, exe, cmd, proc = running.pop(0)
        output = proc.communicate(timeout=1800)[0]
        if proc.returncode != 0:
            pytest.fail(f"command failed ({proc.returncode}): {' '.join(cmd)}\n{output[-20000:]}")
        exes[name] = exe
    return exes


def _ours(arm, q, qd, qdd) -> np.ndarray:
    return np.concatenate(
        [
            arm.mass_matrix(q).ravel(),
            arm.gravity(q),
            arm.inverse_dynamics(q, qd, qdd),
            arm.end_effector_pose(q).ravel(),
            arm.jacobian(q).ravel(),
        ]
    )


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(ARMS))
def test_the_header_rebuilds_the_arm(built, name):
    arm = ARMS[name]()
    exe = built[name]
    rng = np.random.default_rng(4)
    states = rng.uniform(-2, 2, (50, 3, arm.dof))
    stdin = "\n".join(" ".join(repr(float(v)) for v in s.ravel()) for s in states)
    for precision in ("double", "float"):
        args = [str(exe)] + (["float"] if precision == "float" else [])
        out = subprocess.run(
            args, input=stdin, capture_output=True, text=True, timeout=120, check=True
        ).stdout
        rows = [np.array([float.fromhex(v) for v in line.split()]) for line in out.splitlines()]
        assert len(rows) == len(states)
        worst = 0.0
        for s, got in zip(states, rows):
            if precision == "float":
                s = s.astype(np.float32).astype(float)
            want = _ours(arm, *s)
            if precision == "double" and not arm.is_closed_form:
                np.testing.assert_array_equal(got, want)  # the same chain, bit for bit
            else:  # float; or the closed form, whose header holds its equivalent chain
                worst = max(worst, float(np.abs(got - want).max() / max(1.0, np.abs(want).max())))
        limit = 1e-4 if precision == "float" else 1e-13
        assert worst <= limit, (name, precision, worst)
        print(name, precision, f"worst {worst:.3g}")


def test_bad_names():
    with pytest.raises(ValueError, match="'2arm' is not a C\\+\\+ identifier"):
        models.to_header(models.ur5(), "2arm")
    with pytest.raises(ValueError, match="'my-arm' is not a C\\+\\+ identifier"):
        models.to_header(models.ur5(), "my-arm")
    with pytest.raises(TypeError, match="name must be a string"):
        models.to_header(models.ur5(), 3)
    with pytest.raises(TypeError, match="arm must be an arm model"):
        models.to_header("ur5", "ur5")


def test_header_text_is_stable():
    text = models.to_header(models.ur5(), "ur5")
    assert text == models.to_header(models.ur5(), "ur5")
    assert text.startswith("// Generated by fuzzyarm") and "namespace ur5 {" in text
    assert "constexpr int kDof = 6;" in text and "S(-0)" not in text


def test_the_bench_model_headers_are_current():
    """bench/generated/{ur5,panda}.hpp: what to_header writes from the shipped URDFs today."""
    for name, make in (("ur5", models.ur5), ("panda", models.panda)):
        path = ROOT / "bench" / "generated" / f"{name}.hpp"
        assert path.read_text() == models.to_header(make(), name), (
            f"{path} is stale: write it again with fuzzyarm.models.to_header(fuzzyarm.models.{name}(), '{name}')"
        )
