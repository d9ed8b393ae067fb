"""The 1 kHz loop against a plant in another process (examples/realtime_loop.cpp, built against
the installed CMake package): every packet accounted for, the step tracked as ``sim.simulate``
tracks it, nothing allocated in the loop, the plant killed, the controller killed, injected
faults counted and never applied, and the fallback without privileges taken for real.

Timings are printed, never asserted: the checks hold on a loaded machine as on a quiet one.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest
from fuzzyarm import control, models, sim
from fuzzyarm.realtime import _summaries  # the JSON line each side prints at its end, by role

pytestmark = pytest.mark.slow  # builds the examples and runs the loop in real time

TARGET = (np.pi / 10, np.pi / 30)  # the example's default step [rad]


def _run(exe, *args, timeout=60, **popen) -> tuple[int, dict[str, dict], str]:
    proc = subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=timeout, **popen)
    return proc.returncode, _summaries(proc.stdout), proc.stderr


def _timing(label: str, side: dict, *keys: str) -> None:
    for key in keys:
        s = side.get(key)
        if s:
            print(
                f"{label} {key}: min {s['min']:.1f} mean {s['mean']:.1f} p99 {s['p99']:.1f} "
                f"p99.9 {s['p999']:.1f} max {s['max']:.1f} us over {s['count']}"
            )
    print(f"{label} {side['policy']} priority {side['priority']}, overruns {side['overruns']}")


def _check_accounting(c: dict, p: dict) -> None:
    """Every state the plant produced was applied by the controller or counted missing; every
    command the controller sent was applied once by the plant or counted late."""
    assert p["states"] == c["received"] + c["missing"], (p, c)
    assert p["applied"] + p["late_commands"] == c["received"] - c["send_failures"], (p, c)
    assert p["applied"] + p["held"] == p["states"], p
    assert p["duplicate_commands"] == 0 and p["commands_for_faulted"] == 0 and p["bad_commands"] == 0
    assert c["allocations_in_loop"] == 0 and p["allocations_in_loop"] == 0


@pytest.fixture(scope="module")
def loop(installed_examples):
    exe = installed_examples / "realtime_loop"
    assert exe.exists()
    return exe


# The shared 2-core VM stalls at times for tens of milliseconds, both loops at once (seen: 20 to
# 33 ms, three times in two fresh-clone runs), past the 20-period watchdogs; the tests of the
# counts and of the tracking give both sides room for that. The watchdogs have tests of their own
# (killing either side, below) at their defaults.
STALL_ROOM = ("--max-lost", "200", "--watchdog", "200")


def test_loop_tracks_the_step_as_the_offline_simulation(loop):
    seconds = 3.0
    rc, s, err = _run(loop, "run", "--seconds", str(seconds), *STALL_ROOM)
    assert rc == 0, err
    c, p = s["control"], s["plant"]
    _timing("control", c, "latency_us", "compute_us", "state_delay_us")
    _timing("plant", p, "latency_us", "round_trip_us")
    assert c["ended_by_plant"] and not c["stopped_commanding"]
    assert p["samples"] == p["states"] == round(seconds * 1000)
    _check_accounting(c, p)
    assert c["bad_total"] == 0 and c["sequence_back"] == 0
    # The offline run at the same gains: FuzzyPDGravity's documented defaults on the Pelican.
    arm = models.pelican()
    offline = sim.simulate(arm, control.FuzzyPDGravity(arm), sim.step(TARGET), duration=seconds)
    itae, reference = np.array(p["itae"]), np.asarray(offline.itae)
    relative = np.abs(itae - reference) / reference
    print(f"ITAE realtime {itae}, offline {reference}, relative difference {relative}, held {p['held']}")
    # With every command in time, the plant integrated exactly the offline run's arithmetic;
    # a held period (a late command on a loaded machine) moves ITAE by far less than 5 %.
    assert np.all(relative <= (1e-9 if p["held"] == 0 else 0.05))
    assert np.all(np.abs(p["final_error"]) < 1e-3)


def test_injected_faults_are_counted_and_never_applied(loop):
    rc, s, err = _run(
        loop,
        "run",
        "--seconds",
        "2",
        *("--drop-every", "50", "--delay-every", "70", "--corrupt-every", "30", "--replay-every", "40"),
        *STALL_ROOM,
    )
    assert rc == 0, err
    c, p = s["control"], s["plant"]
    print({k: p[k] for k in ("dropped", "delayed", "corrupted", "replayed", "held")}, c["bad"], c["late"])
    assert min(p["dropped"], p["delayed"], p["corrupted"], p["replayed"]) > 10
    _check_accounting(c, p)
    # Bad packets come only from the injection, each kind of damage named.
    assert c["bad_total"] == p["corrupted"]
    kinds = [i % 5 for i in range(1, p["corrupted"] + 1)]  # the plant's damage, one kind after another
    assert c["bad"]["wrong size"] == kinds.count(0) + kinds.count(4)
    assert c["bad"]["wrong version"] == kinds.count(1)
    assert c["bad"]["non-finite value"] == kinds.count(2)
    assert c["bad"]["wrong magic"] == kinds.count(3)
    assert c["sequence_back"] == p["replayed"]
    # A delayed state came after its window: late, never applied (commands_for_faulted is 0).
    assert c["late"] >= p["delayed"]
    assert c["missing"] >= p["dropped"] + p["delayed"] + p["corrupted"]
    assert not c["stopped_commanding"]  # the injected faults, and any stall, stayed under --max-lost
    assert np.all(np.abs(p["final_error"]) < 1e-2)  # the step is still reached


def _start_and_wait_for_plant(loop, *args):
    proc = subprocess.Popen(
        [str(loop), "run", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    lines = []
    for line in proc.stderr:
        lines.append(line)
        if "plant pid" in line:
            return proc, int(line.rsplit(" ", 1)[1]), lines
    proc.kill()
    pytest.fail("the controller never started the plant:\n" + "".join(lines))


def test_a_stall_at_the_end_leaves_the_accounting_whole(loop):
    # A 33 ms stall of the VM at a run's end once gave 3000 states against 2941 received + 74
    # missing: the controller had counted periods past the plant's last state as missing, and the
    # plant's end carried the period it went out in. Injected here: 12 ms (under --max-lost).
    rc, s, err = _run(loop, "run", "--seconds", "1", "--end-stall-ms", "12", *STALL_ROOM)
    assert rc == 0, err
    c, p = s["control"], s["plant"]
    assert c["ended_by_plant"] and not c["stopped_commanding"], c
    assert p["samples"] == p["states"] == 1000
    assert c["missing"] >= 1  # the last state came after its window
    _check_accounting(c, p)


def test_killing_the_plant_stops_the_controller(loop):
    proc, plant, lines = _start_and_wait_for_plant(loop, "--seconds", "30")
    time.sleep(1.0)
    os.kill(plant, signal.SIGKILL)
    killed = time.monotonic()
    out, err = proc.communicate(timeout=20)
    print(f"controller exited {time.monotonic() - killed:.3f} s after the kill")
    err = "".join(lines) + err
    assert proc.returncode == 3, err
    assert "no state from the plant for 20 periods in a row" in err and "stopped commanding" in err
    c = _summaries(out)["control"]
    assert c["stopped_commanding"] and not c["ended_by_plant"]
    assert c["stop_after_last_state"] <= 25
    assert c["allocations_in_loop"] == 0


def test_killing_the_controller_stops_the_plant_on_its_watchdog(loop):
    proc, plant, lines = _start_and_wait_for_plant(loop, "--seconds", "30")
    time.sleep(0.5)
    proc.kill()
    # The plant inherited the pipes: they close when it exits.
    out, err = proc.communicate(timeout=20)
    err = "".join(lines) + err
    assert "[plant] watchdog: no command for 20 periods" in err, err
    p = _summaries(out)["plant"]
    assert p["watchdog_stop"] and p["states"] < 30000


def _unprivileged():
    """The command prefix and preexec that take the realtime privileges away for real."""
    if os.geteuid() == 0:  # CI: root, so drop CAP_SYS_NICE and CAP_IPC_LOCK themselves
        setpriv = shutil.which("setpriv")
        assert setpriv, "setpriv (util-linux) is needed to drop root's capabilities"
        prefix = [setpriv, "--inh-caps=-all", "--bounding-set=-sys_nice,-ipc_lock"]
    else:
        prefix = []

    def limits():
        resource.setrlimit(resource.RLIMIT_RTPRIO, (0, 0))
        resource.setrlimit(resource.RLIMIT_MEMLOCK, (64 * 1024, 64 * 1024))

    return prefix, limits


def test_without_privileges_the_loop_falls_back_to_sched_other(loop):
    prefix, limits = _unprivileged()
    proc = subprocess.run(
        # SCHED_OTHER on a busy machine may wake milliseconds late: the stop rules are relaxed so
        # that the test sees the fallback, not a loaded CI host.
        [
            *prefix,
            str(loop),
            "run",
            "--seconds",
            "0.5",
            *("--max-lost", "1000", "--max-overruns", "1000", "--watchdog", "1000"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
        preexec_fn=limits,
    )
    s = _summaries(proc.stdout)
    print(proc.stderr)
    assert proc.returncode == 0, proc.stderr
    for role in ("control", "plant"):
        side = s[role]
        assert side["policy"] == "SCHED_OTHER" and not side["memory_locked"]
        assert "pthread_setschedparam(SCHED_FIFO, 80): Operation not permitted (EPERM)" in side["fallback"]
        assert "mlockall(MCL_CURRENT | MCL_FUTURE)" in side["fallback"]
        assert (
            f"[{role}] realtime: SCHED_OTHER, memory not locked; fallback: pthread_setschedparam"
            in proc.stderr
        )
    _check_accounting(s["control"], s["plant"])
    _timing("control (no privileges)", s["control"], "latency_us")


CYCLICTEST_SAMPLE = """# Histogram
000000 000000
000001 000000
000002 000090
000003 000009
000004 000000
000005 000001
# Total: 000000100
# Min Latencies: 00002
# Avg Latencies: 00002
# Max Latencies: 02304
# Histogram Overflows: 00000
# Histogram Overflow at cycle number:
# Thread 0:
"""


def test_cyclictest_output_is_read_with_its_percentiles():
    from fuzzyarm import realtime

    r = realtime.parse_cyclictest(CYCLICTEST_SAMPLE)
    assert (r["min"], r["mean"], r["max"], r["count"], r["overflows"]) == (2, 2, 2304, 100, 0)
    assert r["p99"] == 3 and r["p999"] == 5 and r["histogram"][2] == 90
    over = realtime.parse_cyclictest(CYCLICTEST_SAMPLE.replace("Overflows: 00000", "Overflows: 00010"))
    assert over["count"] == 110 and over["p999"] == float("inf")  # among the wake-ups past 2 ms
    with pytest.raises(ValueError, match="cyclictest printed no '# Histogram Overflows' line"):
        realtime.parse_cyclictest("000001 000003\n")


def test_the_report_command_writes_its_tables_figure_and_manifest(tmp_path, capsys):
    """With the program the wheel installs beside the package (no --loop)."""
    from fuzzyarm import cli, outputs, realtime

    assert realtime.loop_program().exists(), "the wheel installs realtime_loop beside fuzzyarm._core"
    if shutil.which("cyclictest") is None:
        pytest.fail("cyclictest is not installed (.ci/run installs rt-tests)")
    out = tmp_path / "rt"
    code = cli.main(["realtime", "--seconds", "1", "--idle-only", "--out", str(out)])
    printed = capsys.readouterr().out
    print(printed)
    assert code == 0, printed
    assert outputs.verify_manifest(out) == []
    result = json.loads((out / "realtime.json").read_text())
    assert set(result["runs"]) == {"fifo-idle", "other-idle"}
    for label, run in result["runs"].items():
        assert run["cyclictest"]["count"] > 900
        assert run["loop"]["control"]["received"] + run["loop"]["control"]["missing"] == 1000
        assert (out / label / "control.csv").read_text().startswith("sequence,latency_ns")
        assert (out / label / "plant.csv").exists()
    text = (out / "realtime.md").read_text()
    assert "| cyclictest wake-up" in text and "| loop wake-up (controller)" in text
    assert (out / "latency.png").stat().st_size > 10000
    assert "fifo-idle: cyclictest max" in printed


def test_the_report_command_refuses_what_it_cannot_run(tmp_path, capsys):
    from fuzzyarm import cli

    assert cli.main(["realtime", "--loop", str(tmp_path / "none"), "--out", str(tmp_path)]) == 2
    assert "no realtime_loop program" in capsys.readouterr().err
    assert cli.main(["realtime", "--seconds", "0.1"]) == 2
    assert "must be in [1, 3600] s" in capsys.readouterr().err
