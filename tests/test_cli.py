"""The command line as people expect it (issue 14 point 7): choice options list their choices,
progress has a rate and an ETA on a terminal and stays short in a log, arguments are checked
before the long work, and a user error is one line with exit code 2, never a traceback."""

from __future__ import annotations

import argparse
import io
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from fuzzyarm import cli, control, outputs, sim, tuning
from fuzzyarm.commands import fis as fis_command
from fuzzyarm.commands import tune as tune_command
from fuzzyarm.commands import tune_all as tune_all_command
from fuzzyarm.experiments import gains, reproduce
from fuzzyarm.experiments import steps as experiment
from fuzzyarm.fuzzy import plots as fuzzyplot

TIPPER = Path(__file__).resolve().parent / "data" / "tipper.fis"


class LongWorkStarted(AssertionError):
    pass


@pytest.fixture
def no_long_work(monkeypatch, tmp_path):
    """Every tuning, experiment and figure fails the test if it starts; the default outputs
    (gains.json, fuzzyarm-results/) would go to tmp_path."""
    monkeypatch.chdir(tmp_path)

    def started(*args, **kwargs):
        raise LongWorkStarted("the long work started before the arguments were checked")

    for module, name in [
        (tuning, "tune"),
        (gains, "tune_all"),
        (reproduce, "run"),
        (experiment, "simulate_cases"),
        (fuzzyplot, "plotmf"),
        (fuzzyplot, "ruleview"),
        (fuzzyplot, "gensurf"),
    ]:
        monkeypatch.setattr(module, name, started)


def run(capsys, argv) -> tuple:
    """cli.main in process: (exit code, stdout, stderr)."""
    code = cli.main([str(a) for a in argv])  # argparse's exits too are returned, not raised
    out = capsys.readouterr()
    return code, out.out, out.err


def subcommand_parsers(parser=None, path=()):
    """(command path, parser) of every parser, the top one included."""
    parser = parser or cli.build_parser()
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from subcommand_parsers(sub, (*path, name))


def option(path, flag):
    parser = dict(subcommand_parsers())[path]
    return next(a for a in parser._actions if flag in a.option_strings)


def test_main_returns_the_exit_code_of_argparse_too(capsys):
    assert run(capsys, ["tune", "--help"])[:2] == (0, run(capsys, ["tune", "-h"])[1])
    assert run(capsys, ["tune", "--swarm", "x"])[0] == 2


# ---- choices ----------------------------------------------------------------------------------


def test_every_option_with_choices_lists_them_in_its_help(monkeypatch):
    monkeypatch.setenv("COLUMNS", "1000")  # no wrapped lines
    checked = 0
    for path, parser in subcommand_parsers():
        lines = parser.format_help().splitlines()
        for action in parser._actions:
            if not action.option_strings or action.choices is None:
                continue
            at = next(k for k, ln in enumerate(lines) if ln.strip().startswith(action.option_strings[-1]))
            entry = lines[at]  # the option, and its help on the next line when the option is long
            if at + 1 < len(lines) and lines[at + 1].startswith(" " * 8):
                entry += lines[at + 1]
            missing = [
                c for c in action.choices if str(c) not in entry.split(action.option_strings[-1], 1)[1]
            ]
            assert not missing, (path, action.option_strings, missing, entry)
            checked += 1
    assert checked >= 6  # controller, scenario, rule base, method, plant, only, scalar


def test_choices_are_the_enumerations_of_the_library():
    assert option(("tune",), "--controller").choices == tuple(control.CONTROLLERS)
    assert option(("tune",), "--rule-base").choices == control.RULE_BASES
    assert option(("reproduce",), "--plant").choices == reproduce.PLANTS
    from fuzzyarm.experiments import tracking

    assert set(option(("tune-all",), "--only").choices) == {
        *gains.TUNED,
        *gains.ABLATION_RETUNED,
        *tracking.CONTROLLERS,
    }
    scenarios = option(("tune",), "--scenario").choices
    assert {*sim.SCENARIOS, "disturbed"} <= set(scenarios)
    for name in scenarios:  # each one the tuner takes
        tuning.Case.parse(name, (0.1, 0.1))
    fix_help = option(("tune",), "--fix").help
    for value in (*control.DISCRETIZATIONS, *control.TUNING_MODES, *control.INERTIA_ESTIMATES):
        assert value in fix_help


@pytest.mark.parametrize(
    "argv, choices",
    [
        (["tune", "--controller", "pd"], tuple(control.CONTROLLERS)),
        (["tune", "--rule-base", "8"], control.RULE_BASES),
        (["tune", "--scenario", "windy"], tune_command.SCENARIOS),
        (["tune", "--method", "newton"], tune_command.METHODS),
        (["reproduce", "--plant", "bullet"], reproduce.PLANTS),
        (["tune-all", "--only", "LQR"], tune_all_command.LABELS),
        (["fis", "header", "builtin:7", "--scalar", "half", "--out", "x.hpp"], fis_command.SCALARS),
    ],
)
def test_a_bad_choice_is_one_line_listing_the_choices(capsys, no_long_work, argv, choices):
    code, out, err = run(capsys, argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "invalid choice" in err, err
    assert all(str(c) in err for c in choices), err


# ---- user errors ------------------------------------------------------------------------------


@pytest.fixture
def inputs(tmp_path):
    """Files a user may get wrong, in tmp_path."""
    (tmp_path / "file").write_text("not a folder")
    (tmp_path / "corrupt.json").write_text('{"controller": "pid", "params": ')
    (tmp_path / "not-gains.json").write_text("{}")
    (tmp_path / "empty").mkdir()
    (tmp_path / "in.csv").write_text("service,food\n3,8\n")
    return tmp_path


USER_ERRORS = [
    (["tune", "--swarm", "many"], "--swarm: expected an integer"),
    (["tune", "--iterations", "-1"], "--iterations: must be >= 0"),
    (["tune", "--fraction", "nan"], "--fraction: must be finite and >= 0"),
    (["tune", "--effort-weight", "-1"], "--effort-weight: must be finite and >= 0"),
    (["tune", "--duration", "0"], "--duration: must be positive"),
    (["tune", "--target", "pi/0,1"], "--target: expected comma-separated numbers"),
    (["tune", "--target", "1,2,3"], "--target needs 2 values"),
    (["tune", "--seeds", "1,x"], "--seeds: expected comma-separated integers"),
    (["tune", "--fix", "theta"], "expected NAME=VALUE"),
    (["tune", "--fix", "tuning_mode=sideways"], "must be one of bounded, literal, off"),
    (["tune", "--fix", "stiffness=3"], "unknown parameter 'stiffness'"),
    (["tune", "--chunks", "4"], "needs --dask"),
    (["tune", "--method", "gradient", "--polish", "3"], "--polish runs gradient steps after pso"),
    (["tune", "--out", "{tmp}"], "is a directory, expected a file name"),
    (["tune", "--out", "{tmp}/missing/g.json"], "does not exist"),
    (["tune", "--out", "{tmp}/file/g.json"], "is not a folder"),
    (["reproduce", "--seeds", "1"], "--seeds: must be >= 2"),
    (["reproduce", "--gains", "{tmp}/missing.json"], "cannot read --gains"),
    (["reproduce", "--gains", "{tmp}/corrupt.json"], "cannot read --gains"),
    (["reproduce", "--gains", "{tmp}/not-gains.json"], "no 'controller' entry"),
    (["reproduce", "--gains", "{tmp}/empty"], "no gains files of `fuzzyarm tune-all`"),
    (["reproduce", "--default-gains", "--gains", "{tmp}/empty"], "takes no --gains"),
    (["reproduce", "--out", "{tmp}/file/results"], "cannot create output folder"),
    (["tune-all", "--out", "{tmp}/file"], "is not a folder"),
    (["fis"], "the following arguments are required"),
    (["fis", "show", "{tmp}/missing.fis"], "missing.fis: no such file"),
    (["fis", "eval", "builtin:7", "a lot"], "expected a number"),
    (["fis", "eval", "builtin:49", "1", "--csv", "{tmp}/in.csv"], "not both"),
    (["fis", "plot", "builtin:49", "--at", "1,x", "--out", "{tmp}/figs"], "expected a number"),
    (["fis", "plot", "builtin:49", "--out", "{tmp}/file"], "is not a folder"),
    (["fis", "header", "builtin:7", "--out", "{tmp}"], "is a directory"),
    (["launch"], "invalid choice: 'launch'"),
]


@pytest.mark.parametrize("argv, message", USER_ERRORS, ids=[" ".join(a) for a, _ in USER_ERRORS])
def test_a_user_error_is_one_line_and_exit_code_2(capsys, no_long_work, inputs, argv, message):
    code, out, err = run(capsys, [a.replace("{tmp}", str(inputs)) for a in argv])
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("fuzzyarm") and ": error: " in err, err
    assert message in err, err
    assert out == ""


# A few through the interpreter: what a shell sees (no traceback). That the answer comes before any
# work is checked in-process by the no_long_work fixture, not by a clock (shared CI machines).
SUBPROCESS_ERRORS = [
    ["tune", "--controller", "pd"],
    ["tune", "--out", "{tmp}"],
    ["reproduce", "--gains", "{tmp}/corrupt.json"],
    ["tune-all", "--out", "{tmp}/file"],
    ["fis", "eval", "builtin:7", "x"],
]


@pytest.mark.parametrize("argv", SUBPROCESS_ERRORS, ids=[" ".join(a) for a in SUBPROCESS_ERRORS])
def test_a_user_error_from_the_shell_has_no_traceback(inputs, argv):
    args = [a.replace("{tmp}", str(inputs)) for a in argv]
    proc = subprocess.run(
        [sys.executable, "-m", "fuzzyarm", *args], capture_output=True, text=True, timeout=60, cwd=inputs
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert proc.stderr.startswith(f"fuzzyarm {argv[0]}") and proc.stdout == ""


# ---- outputs checked before the work ----------------------------------------------------------


@pytest.fixture
def read_only_folder(tmp_path):
    """A folder no file can be created in (root writes anywhere, so then /sys, which refuses)."""
    if os.geteuid() != 0:
        folder = tmp_path / "read-only"
        folder.mkdir()
        folder.chmod(0o555)
        yield folder
        folder.chmod(0o755)
        return
    try:
        outputs.check_writable("/sys/probe")
    except outputs.OutputError:
        yield Path("/sys")
        return
    pytest.skip("no folder refuses files here")


@pytest.mark.parametrize(
    "argv",
    [
        ["tune", "--out", "{ro}/gains.json"],
        ["reproduce", "--out", "{ro}/results"],
        ["tune-all", "--out", "{ro}/gains"],
        ["fis", "plot", str(TIPPER), "--out", "{ro}/figs"],
        ["fis", "header", str(TIPPER), "--out", "{ro}/tipper.hpp"],
    ],
    ids=lambda a: a[0] if a[0] != "fis" else f"fis {a[1]}",
)
def test_an_unwritable_out_fails_before_the_work(capsys, no_long_work, read_only_folder, argv):
    code, out, err = run(
        capsys, [a.replace("{ro}", str(read_only_folder)) for a in argv]
    )  # no_long_work: nothing started
    assert code == 2 and err.count("\n") == 1 and str(read_only_folder) in err, err


def test_tune_all_checks_every_file_before_the_first_tuning(capsys, no_long_work, tmp_path):
    last = gains.file_name(*gains.entries()[-1])
    (tmp_path / last).mkdir()  # the last file it would write is a folder
    code, _, err = run(capsys, ["tune-all", "--out", tmp_path])
    assert code == 2 and last in err and "is a directory" in err, err


def test_fis_plot_checks_every_figure_before_the_first(capsys, no_long_work, tmp_path):
    (tmp_path / "surface.png").mkdir()
    code, _, err = run(capsys, ["fis", "plot", TIPPER, "--out", tmp_path])
    assert code == 2 and "surface.png" in err and "is a directory" in err, err


# ---- progress ---------------------------------------------------------------------------------


class Terminal(io.StringIO):
    def isatty(self):
        return True


class Clock:
    def __init__(self):
        self.now = 1000.0

    def __call__(self):
        return self.now


def test_progress_on_a_terminal_redraws_one_line_ten_times_a_second_at_most():
    screen, clock = Terminal(), Clock()
    bar = cli.Progress("reproduce", 1000, "runs", stream=screen, clock=clock)
    for done in range(1, 1001):  # 1000 updates over 2 s
        clock.now += 0.002
        bar.update(done)
        if done == 500:  # the last line drawn, up to 0.1 s old
            drawn = screen.getvalue().rsplit("\r", 1)[1].rstrip()
            assert re.fullmatch(
                r"\[reproduce\] (4\d\d|500)/1000 runs \((4\d|50)%\), 500 runs/s, ETA 0:01", drawn
            )
    bar.close()
    text = screen.getvalue()
    assert "\n" not in text[:-1] and text.endswith("\n")
    assert 15 <= text.count("\r") <= 22  # ~10 a second, and the last
    last = text.rstrip("\n").rsplit("\r", 1)[1]
    assert last.startswith("[reproduce] 1000/1000 runs (100%), 500 runs/s, 0:02 elapsed")


def test_progress_in_a_log_is_a_few_plain_lines():
    log, clock = io.StringIO(), Clock()
    with cli.Progress("tune", 10_000, "generations", stream=log, clock=clock) as bar:
        for done in range(10_001):  # 10,000 updates over 200 s
            bar.update(done, f"best cost {1 / (done + 1):.3g}")
            clock.now += 0.02
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue()
    assert 10 <= len(lines) <= 12, lines  # the first, one a 10 % step, the last
    assert lines[0] == "[tune] 0/10000 generations (0%), ETA --; best cost 1"
    assert lines[-1].startswith("[tune] 10000/10000 generations (100%), 50 generations/s, 3:20 elapsed")


def test_progress_in_a_log_shows_a_slow_loop_each_minute_and_every_step_of_a_short_one():
    log, clock = io.StringIO(), Clock()
    with cli.Progress("tune-all", 1000, "files", stream=log, clock=clock) as bar:
        for done in range(50):  # 5 % in 10 minutes
            bar.update(done)
            clock.now += 12.0
    assert 9 <= len(log.getvalue().splitlines()) <= 11  # one a minute
    log, clock = io.StringIO(), Clock()
    with cli.Progress("tune-all", 5, "files", stream=log, clock=clock) as bar:
        for done in range(6):
            bar.update(done)
            clock.now += 30.0
    assert [ln.split(" (")[0] for ln in log.getvalue().splitlines()] == [
        f"[tune-all] {k}/5 files" for k in range(6)
    ]


def test_progress_messages_and_quiet():
    screen, clock = Terminal(), Clock()
    bar = cli.Progress("reproduce", 10, "runs", stream=screen, clock=clock)
    bar.update(3)
    bar.message("half way")  # the incomplete line is wiped, not left behind
    clock.now += 1
    bar.update(10)
    bar.message("plotting")  # the complete line stays
    bar.close()
    lines = screen.getvalue().split("\n")
    assert lines[0].endswith("\r[reproduce] half way") and lines[0].count("3/10") == 1
    assert "10/10 runs (100%)" in lines[1] and lines[2] == "[reproduce] plotting" and lines[3] == ""
    quiet = Terminal()
    bar = cli.Progress("tune", 10, "generations", quiet=True, stream=quiet)
    bar.update(5)
    bar.message("x")
    bar.close()
    assert quiet.getvalue() == ""


def test_tune_reports_progress_in_plain_lines_when_not_on_a_terminal(capsys, tmp_path):
    argv = ["tune", "--scenario", "certain", "--target", "0.3,0.1", "--duration", "0.05"]
    argv += ["--swarm", "2", "--iterations", "2", "--out", tmp_path / "g.json"]
    code, out, err = run(capsys, argv)
    assert code == 0 and out.startswith("best cost")
    assert "\r" not in err
    lines = err.splitlines()
    assert lines[0].startswith("[tune] 0/2 generations (0%), ETA --; best cost")
    assert lines[-1].startswith("[tune] 2/2 generations (100%)") and "sim/s" in lines[-1]
    code, out, err = run(capsys, [*argv, "--quiet"])
    assert code == 0 and err == ""


def test_tune_uses_its_fraction(monkeypatch, capsys, tmp_path):
    seen = {}

    def tune(problem, **kwargs):
        seen["fractions"] = {c.fraction for c in problem.cases}
        raise KeyboardInterrupt

    monkeypatch.setattr(tuning, "tune", tune)
    code, _, err = run(capsys, ["tune", "--fraction", "0.25", "--out", tmp_path / "g.json"])
    assert code == 130 and seen["fractions"] == {0.25}


def test_reproduce_counts_its_runs_and_keeps_its_messages(monkeypatch, capsys, tmp_path):
    def fake_run(out, progress, **kwargs):
        progress("simulating 1500 closed-loop runs (3 s each), 20 noise draws per disturbed case")
        for done in (512, 1024, 1500):
            progress(f"{done}/1500 runs")
        progress("plotting")
        return {"claims": [], "files": [], "rows": [], "tracking_rows": [], "seconds": 0.0}

    monkeypatch.setattr(reproduce, "run", fake_run)
    code, _, err = run(capsys, ["reproduce", "--out", tmp_path / "results"])
    lines = err.splitlines()
    assert code == 0 and lines[0].startswith("[reproduce] simulating 1500")
    assert lines[1].startswith("[reproduce] 512/1500 runs (34%)")
    assert lines[-2].startswith("[reproduce] 1500/1500 runs (100%)") and lines[-1] == "[reproduce] plotting"
    assert len(lines) == 4  # 1024/1500 came within 2 s: a log keeps it short


def test_tune_all_counts_its_files(monkeypatch, capsys, tmp_path):
    def fake_tune_all(out, only, progress):
        files = [gains.file_name("PID", w) for w in gains.EFFORT_WEIGHTS]
        for name in files:
            progress(f"PID -> {name}")
        return files

    monkeypatch.setattr(gains, "tune_all", fake_tune_all)
    code, out, err = run(capsys, ["tune-all", "--only", "PID", "--out", tmp_path])
    lines = err.splitlines()
    assert code == 0 and out == f"wrote 5 gains files to {tmp_path}\n"
    assert lines[0] == "[tune-all] 0/5 files (0%), ETA --; PID -> pid_w0.json"
    assert lines[-1].startswith("[tune-all] 5/5 files (100%)")


def test_tune_all_reads_only_once_and_refuses_unknown_labels(monkeypatch, tmp_path):
    # a generator as `only` was used up by its first `in` check: only the first label was tuned
    calls = []
    # tune-all calls the tuner as a function (never through argv): no tuning runs here
    monkeypatch.setattr(tuning, "tune", lambda problem, **kw: calls.append(problem.controller))
    monkeypatch.setattr(tuning, "save_gains", lambda path, *a: Path(path).write_text("{}"))
    files = gains.tune_all(tmp_path, only=(label for label in ("CTC", "PID")), weights=(0.0,))
    assert files == [tmp_path / gains.file_name("PID"), tmp_path / gains.file_name("CTC")]
    assert calls == ["pid", "computed-torque"]
    calls.clear()
    with pytest.raises(ValueError, match="unknown controller label 'PD'"):
        gains.tune_all(tmp_path, only=["PID", "PD"])
    with pytest.raises(TypeError, match="not the string 'PID'"):
        gains.tune_all(tmp_path, only="PID")
    assert calls == []  # refused before any run


# ---- Ctrl-C (tests/test_reliability.py runs it for real) ---------------------------------------


def test_ctrl_c_in_tune_all_exits_130_as_in_tune(monkeypatch, capsys, tmp_path):
    # tune-all runs tune through cli.main: the inner one used to swallow Ctrl-C (exit 130), and
    # tune-all then failed with a RuntimeError traceback.
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(tuning, "tune", interrupted)
    code, _, err = run(capsys, ["tune-all", "--only", "PID", "--out", tmp_path])
    assert code == 130 and err.splitlines()[-1] == "fuzzyarm tune-all: interrupted", err
    assert list(tmp_path.iterdir()) == []


def test_ctrl_c_ends_the_progress_line_first(monkeypatch, tmp_path):
    def interrupted(problem, callback, **kwargs):
        callback(0, 1.0, 2)
        raise KeyboardInterrupt

    monkeypatch.setattr(tuning, "tune", interrupted)
    screen = Terminal()
    monkeypatch.setattr(sys, "stderr", screen)
    assert cli.main(["tune", "--out", str(tmp_path / "g.json")]) == 130
    drawn, interrupted_line = screen.getvalue().rstrip("\n").rsplit("\n", 1)
    assert (
        drawn.startswith("\r[tune] 0/20 generations (0%)")
        and interrupted_line == "fuzzyarm tune: interrupted"
    )
