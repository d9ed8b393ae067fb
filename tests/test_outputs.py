"""fuzzyarm.outputs: atomic files, writable-path checks and the run manifest (issue 15)."""

from __future__ import annotations

import json
import os
import re
import stat

import pytest
from fuzzyarm import outputs


def test_check_writable(tmp_path):
    assert outputs.check_writable(tmp_path / "x.json") == (tmp_path / "x.json").absolute()
    assert list(tmp_path.iterdir()) == []  # the probe is removed
    with pytest.raises(outputs.OutputError, match="does not exist"):
        outputs.check_writable(tmp_path / "missing" / "dir" / "x.json")
    assert outputs.check_writable(tmp_path / "made" / "x.json", make_parents=True).parent.is_dir()
    with pytest.raises(outputs.OutputError, match="is a directory"):
        outputs.check_writable(tmp_path)
    (tmp_path / "file").write_text("")
    with pytest.raises(outputs.OutputError, match="not a folder"):
        outputs.check_writable(tmp_path / "file" / "x.json")


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_check_writable_read_only_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(stat.S_IRUSR | stat.S_IXUSR)
    try:
        with pytest.raises(outputs.OutputError, match="cannot write"):
            outputs.check_writable(ro / "x.json")
    finally:
        ro.chmod(stat.S_IRWXU)


def test_atomic_write_replaces_whole_or_not_at_all(tmp_path):
    target = tmp_path / "table.csv"
    outputs.write_atomic(target, "old\n")
    assert target.read_text() == "old\n"
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~mask  # the usual mode, not mkstemp's 0600
    # An interruption while writing: the final name keeps its old content, no temporary is left.
    with pytest.raises(KeyboardInterrupt):
        with outputs.atomic_path(target) as tmp:
            tmp.write_text("new, trunc")
            raise KeyboardInterrupt
    assert target.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["table.csv"]
    with outputs.atomic_path(target) as tmp:
        assert tmp.parent == target.parent and tmp.name != target.name
        tmp.write_text("new\n")
        assert target.read_text() == "old\n"  # not visible before the rename
    assert target.read_text() == "new\n"


def test_manifest_is_written_last_and_detects_incomplete_runs(tmp_path):
    assert outputs.verify_manifest(tmp_path) == ["no manifest.json: the run did not finish"]
    outputs.write_atomic(tmp_path / "a.csv", "1,2\n")
    outputs.write_atomic(tmp_path / "fig.png", b"\x89PNG....")
    path = outputs.write_manifest(
        tmp_path,
        ["a.csv", tmp_path / "fig.png"],
        {"gains": "tuned", "seed": 3},
        commit="0" * 40,
        command="fuzzyarm reproduce",
    )
    doc = json.loads(path.read_text())
    assert doc["commit"] == "0" * 40 and doc["arguments"] == {"gains": "tuned", "seed": 3}
    assert [f["path"] for f in doc["files"]] == ["a.csv", "fig.png"]
    assert doc["files"][0]["bytes"] == 4
    assert outputs.verify_manifest(tmp_path) == []
    (tmp_path / "fig.png").write_bytes(b"\x89PNG")  # truncated after the fact
    assert outputs.verify_manifest(tmp_path) == ["fig.png: changed since the manifest was written"]
    (tmp_path / "a.csv").unlink()
    assert "a.csv: missing" in outputs.verify_manifest(tmp_path)
    with pytest.raises(outputs.OutputError, match="does not exist"):
        outputs.write_manifest(tmp_path, ["a.csv"], {})


def test_current_commit_is_a_sha_or_none(tmp_path):
    commit = outputs.current_commit()
    assert commit is None or (len(commit) == 40 and all(c in "0123456789abcdef" for c in commit))
    assert outputs.current_commit(tmp_path) is None  # not a git tree


@pytest.mark.parametrize(
    "doc, problem",
    [
        ({"files": [{"path": "a.csv", "bytes": 4}]}, r"files\[0\] is missing key 'sha256'"),
        ({"files": [{"bytes": 4}]}, r"files\[0\] is missing key 'path', 'sha256'"),
        ({"manifest_version": 1}, "missing key 'files'"),
        ({"files": {"a.csv": 4}}, "key 'files' is not a list"),
        ({"files": ["a.csv"]}, r"files\[0\] is not an object"),
        ({"files": [{"path": 3, "bytes": 4, "sha256": "0"}]}, r"files\[0\] key 'path' is not a string"),
        ([1, 2], "not a JSON object"),
    ],
)
def test_a_malformed_manifest_is_a_problem_naming_the_key_and_the_file(tmp_path, doc, problem):
    outputs.write_atomic(tmp_path / "a.csv", "1,2\n")
    manifest = tmp_path / "manifest.json"
    manifest.write_text(json.dumps(doc))
    problems = outputs.verify_manifest(tmp_path)
    assert len(problems) == 1
    assert problems[0].startswith(f"manifest.json is malformed ({str(manifest)!r}): ")
    assert re.search(problem, problems[0]), problems[0]


def test_a_malformed_entry_does_not_hide_the_others(tmp_path):
    outputs.write_atomic(tmp_path / "a.csv", "1,2\n")
    outputs.write_manifest(tmp_path, ["a.csv"], {}, commit="0" * 40)
    doc = json.loads((tmp_path / "manifest.json").read_text())
    doc["files"] = [{"path": "b.csv"}] + doc["files"] + [{"path": "gone.csv", "bytes": 1, "sha256": "0"}]
    (tmp_path / "manifest.json").write_text(json.dumps(doc))
    problems = outputs.verify_manifest(tmp_path)
    assert len(problems) == 2
    assert "files[0] is missing key 'bytes', 'sha256'" in problems[0]
    assert problems[1] == "gone.csv: missing"


@pytest.mark.skipif(not os.path.isfile("/proc/self/status"), reason="no /proc (not Linux)")
def test_umask_is_read_without_changing_it(monkeypatch):
    """On Linux the umask comes from /proc/self/status: os.umask, which sets the process-wide
    mask (seen by every thread) to read it, is not called."""
    with open("/proc/self/status") as f:
        if not any(line.startswith("Umask:") for line in f):
            pytest.skip("/proc/self/status has no Umask line (Linux before 4.7)")
    old = os.umask(0o027)
    try:
        calls = []
        real = os.umask

        def spy(mask):
            calls.append(mask)
            return real(mask)

        monkeypatch.setattr(os, "umask", spy)
        assert outputs._umask() == 0o027
        assert calls == []
        # Without /proc: the old way, set and restored.
        monkeypatch.setattr(outputs, "_PROC_STATUS", "/nonexistent/status")
        assert outputs._umask() == 0o027
        assert len(calls) == 2 and calls[1] == 0o027
        assert real(0o027) == 0o027  # restored
    finally:
        os.umask(old)
