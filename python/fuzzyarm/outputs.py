"""Atomic, checked outputs for the commands that write files (``fuzzyarm tune``, ``reproduce``).

- :func:`check_writable` before the work starts: the folder exists (or can be made) and a file
  can be created in it, so a long run never ends in "No such file or directory".
- :func:`atomic_path` / :func:`write_atomic`: a file is written under a temporary name in the
  same folder, flushed to disk (fsync) and renamed over its final name with :func:`os.replace`
  only once complete. An interrupted run leaves its final names untouched (old content or
  nothing), never a truncated file under a final name.
- :func:`write_manifest`, written LAST by a run: the commit (when known), the arguments and the
  list of files with their sizes and SHA-256. A folder without a manifest, or whose files do not
  match it, is an incomplete run.
"""

from __future__ import annotations

import contextlib
import datetime
import hashlib
import json
import os
import subprocess
import tempfile
from collections.abc import Iterable, Iterator, Mapping
from pathlib import Path

__all__ = [
    "OutputError",
    "check_writable",
    "atomic_path",
    "write_atomic",
    "write_manifest",
    "verify_manifest",
    "current_commit",
    "MANIFEST_VERSION",
]

MANIFEST_VERSION = 1


class OutputError(ValueError):
    """An output path that cannot be written (a user error: exit code 2 on the command line)."""


def check_writable(path: str | os.PathLike, make_parents: bool = False) -> Path:
    """Raises :class:`OutputError` unless a file can be written at ``path``.

    ``path`` is a file to be (re)written. Its folder must exist (``make_parents``: it is created)
    and accept a new file, which is tested by creating and removing a temporary one. The
    returned path is absolute.

    Parameters
    ----------
    path : str or os.PathLike
        The file to be (re)written; ``~`` is expanded.
    make_parents : bool, optional
        Create the missing folders. Default: ``False``.

    Returns
    -------
    pathlib.Path
        ``path``, absolute (``~`` expanded, symbolic links kept).

    Raises
    ------
    OutputError
        ``path`` is a directory, its folder does not exist (without ``make_parents``), cannot be
        created, is not a folder, or does not accept a new file.
    """
    target = Path(path).expanduser().absolute()
    if target.is_dir():
        raise OutputError(f"output {str(path)!r} is a directory, expected a file name")
    folder = target.parent
    if not folder.exists():
        if not make_parents:
            raise OutputError(f"output folder {str(folder)!r} of {str(path)!r} does not exist")
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"cannot create output folder {str(folder)!r}: {exc.strerror}") from None
    if not folder.is_dir():
        raise OutputError(f"output folder {str(folder)!r} of {str(path)!r} is not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".probe", dir=folder)
    except OSError as exc:
        raise OutputError(f"cannot write in output folder {str(folder)!r}: {exc.strerror}") from None
    os.close(fd)
    os.unlink(probe)
    return target


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yields a temporary path beside ``path``, renamed to ``path`` once complete.

    On normal exit the temporary file is fsynced and renamed to ``path`` (atomically, replacing
    an old file), on an exception (KeyboardInterrupt too) it is removed and ``path`` keeps its
    old content. A context manager: ``with atomic_path(p) as tmp: write(tmp)``.

    Parameters
    ----------
    path : str or os.PathLike
        The final file; its folder must exist.

    Yields
    ------
    pathlib.Path
        The temporary file to write (an empty file, created with the usual permissions, named
        ``.<name>.<random>.tmp`` in the folder of ``path``).
    """
    target = Path(path)
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{target.name}.", suffix=".tmp", dir=target.parent if str(target.parent) else "."
    )
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; a final file gets the usual mode
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, target)
        _fsync_folder(target.parent)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


def write_atomic(path: str | os.PathLike, data: bytes | str) -> Path:
    """Writes ``data`` (text is UTF-8) to ``path`` atomically (see :func:`atomic_path`).

    Parameters
    ----------
    path : str or os.PathLike
        The file to (over)write; its folder must exist.
    data : bytes or str
        The content; a str is encoded as UTF-8.

    Returns
    -------
    pathlib.Path
        ``path`` as a :class:`pathlib.Path`.
    """
    payload = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    with atomic_path(path) as tmp:
        tmp.write_bytes(payload)
    return Path(path)


def current_commit(folder: str | os.PathLike | None = None) -> str | None:
    """The git commit of ``folder`` (default: this package's source tree), or None if unknown.

    Parameters
    ----------
    folder : str or os.PathLike or None, optional
        A folder inside a git work tree. Default: ``None``, the folder of this module.

    Returns
    -------
    str or None
        The 40-digit hash of ``HEAD``; None if git is missing, fails or takes over 10 s, or the
        folder is not in a git work tree.
    """
    where = Path(folder) if folder is not None else Path(__file__).resolve().parent
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=where, capture_output=True, text=True, timeout=10
        )
    except (OSError, subprocess.SubprocessError):
        return None
    commit = out.stdout.strip()
    return commit if out.returncode == 0 and len(commit) == 40 else None


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write_manifest(
    folder: str | os.PathLike,
    files: Iterable[str | os.PathLike],
    arguments: Mapping | list,
    name: str = "manifest.json",
    commit: str | None = None,
    command: str | None = None,
) -> Path:
    """Writes ``folder/name`` (atomically), the last file of a run.

    The manifest holds the format version, time, commit (``commit`` or :func:`current_commit`),
    command, arguments and each file's size and SHA-256. Every file must exist: a manifest is
    only written for a complete set.

    Parameters
    ----------
    folder : str or os.PathLike
        The run's folder.
    files : collections.abc.Iterable of str or os.PathLike
        The run's files, relative to ``folder`` or absolute.
    arguments : collections.abc.Mapping or list
        The run's arguments (a mapping is stored as a JSON object, a list as an array).
    name : str, optional
        The manifest's file name in ``folder``. Default: ``"manifest.json"``.
    commit : str or None, optional
        The commit to record. Default: ``None``, :func:`current_commit` of the package.
    command : str or None, optional
        The command that made the run. Default: ``None``.

    Returns
    -------
    pathlib.Path
        The manifest's path, ``folder/name``.

    Raises
    ------
    OutputError
        A file of ``files`` does not exist.

    Notes
    -----
    The manifest is a JSON object with the keys ``manifest_version`` (:data:`MANIFEST_VERSION`),
    ``written`` (UTC, ISO 8601, seconds), ``commit``, ``command``, ``arguments`` and ``files``
    (a list of ``{"path", "bytes", "sha256"}``, ``path`` relative to ``folder``).
    """
    root = Path(folder)
    entries = []
    for f in files:
        p = Path(f)
        full = p if p.is_absolute() else root / p
        if not full.is_file():
            raise OutputError(f"manifest: output file {str(full)!r} does not exist")
        rel = os.path.relpath(full, root)
        entries.append({"path": rel, "bytes": full.stat().st_size, "sha256": _sha256(full)})
    manifest = {
        "manifest_version": MANIFEST_VERSION,
        "written": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "commit": commit if commit is not None else current_commit(),
        "command": command,
        "arguments": arguments if isinstance(arguments, list) else dict(arguments),
        "files": entries,
    }
    return write_atomic(root / name, json.dumps(manifest, indent=2, sort_keys=True) + "\n")


def verify_manifest(folder: str | os.PathLike, name: str = "manifest.json") -> list[str]:
    """Problems of a run's folder: a missing manifest, or files missing or changed since it was
    written. An empty list means the set is complete.

    Parameters
    ----------
    folder : str or os.PathLike
        The run's folder.
    name : str, optional
        The manifest's file name in ``folder``. Default: ``"manifest.json"``.

    Returns
    -------
    list of str
        One message per problem: no manifest, an unreadable manifest, a malformed one (not a
        JSON object, no ``files`` list, or an entry of ``files`` that is not an object, lacks
        ``path``, ``bytes`` or ``sha256``, or has a ``path`` that is not a string; the message
        names the key and the manifest's path), or a file missing or whose size or SHA-256
        differs from the manifest's; empty when the set is complete.
    """
    root = Path(folder)
    path = root / name
    if not path.is_file():
        return [f"no {name}: the run did not finish"]
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        return [f"{name} is unreadable: {exc}"]
    where = f"{name} is malformed ({str(path)!r})"
    if not isinstance(manifest, dict):
        return [f"{where}: not a JSON object"]
    if "files" not in manifest:
        return [f"{where}: missing key 'files'"]
    if not isinstance(manifest["files"], list):
        return [f"{where}: key 'files' is not a list"]
    problems = []
    for i, entry in enumerate(manifest["files"]):
        if not isinstance(entry, dict):
            problems.append(f"{where}: files[{i}] is not an object")
            continue
        missing = [k for k in ("path", "bytes", "sha256") if k not in entry]
        if missing:
            problems.append(f"{where}: files[{i}] is missing key {', '.join(map(repr, missing))}")
            continue
        if not isinstance(entry["path"], str):
            problems.append(f"{where}: files[{i}] key 'path' is not a string")
            continue
        f = root / entry["path"]
        if not f.is_file():
            problems.append(f"{entry['path']}: missing")
        elif f.stat().st_size != entry["bytes"] or _sha256(f) != entry["sha256"]:
            problems.append(f"{entry['path']}: changed since the manifest was written")
    return problems


_PROC_STATUS = "/proc/self/status"


def _umask() -> int:
    """The process's umask, without changing it where the system allows.

    ``os.umask`` can only read the mask by setting a new one, and the mask is process-wide: a
    file another thread creates between the two calls would get the temporary mask. So the mask
    is read from the ``Umask:`` line of ``/proc/self/status`` (Linux 4.7 and later), which
    changes nothing. Elsewhere (no such file or line) it falls back to setting and restoring
    it with ``os.umask``, which is not safe against files created by other threads meanwhile.

    Returns
    -------
    int
        The umask, e.g. ``0o022``.
    """
    try:
        with open(_PROC_STATUS, encoding="utf-8", errors="replace") as f:  # Name: may be any bytes
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _fsync_folder(folder: Path) -> None:
    # The rename itself is durable only once the folder entry is on disk (POSIX); best effort.
    with contextlib.suppress(OSError):
        fd = os.open(folder if str(folder) else ".", os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
