"""fuzzyarm.outputs: atomic files, writable-path checks and the run manifest (issue 15)."""

from __future__ import annotations

import json
import os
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
