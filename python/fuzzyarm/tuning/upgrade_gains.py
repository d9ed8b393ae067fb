"""Converts gains files of format 1 (fuzzyarm 0.1) to format 2, moving values only.

    python -m fuzzyarm.tuning.upgrade_gains PATH [PATH ...]

A path is a gains file or a folder (its ``*.json`` files, recursively). Format 1 wrote each
tuned gain twice: in ``params`` and under ``tuned`` (by label: ``Kp[0]``, ``theta[1]``, the
online law's ``adaptation_gain`` in ``basis``). Format 2 keeps ``params`` and lists the tuned
labels under ``free``. Nothing is retuned and no value changes: a file whose two copies differ
is refused, not converted. Files of format 2 are left as they are. Exit code 0 when every path
was converted or already current, 2 on the first refusal or unreadable file.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from .gain_files import GAINS_FORMAT, tuned_values

__all__ = ["upgrade", "main"]


def upgrade(doc: dict, where: str = "gains file") -> dict:
    """The format-2 document of a format-1 one (a format-2 one is returned as it is).

    Parameters
    ----------
    doc : dict
        A gains document.
    where : str, optional
        Its name, for the error message. Default: ``"gains file"``.

    Returns
    -------
    dict
        The same entries in the same order, ``format`` after ``params`` and ``tuned`` replaced
        by ``free`` (its labels).

    Raises
    ------
    ValueError
        If a tuned value differs from its copy in ``params`` (or ``basis``), or one is missing.
    """
    if "tuned" not in doc:
        return doc
    tuned = doc["tuned"]
    try:
        copies = tuned_values({**doc, "free": list(tuned)})
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}; not converted") from None
    for label, value in tuned.items():
        copy = copies[label]
        if copy != value:  # exact: a conversion moves values, it never changes one
            raise ValueError(f"{where}: tuned {label} is {value!r} but params holds {copy!r}; not converted")
    out: dict = {}
    for key, value in doc.items():
        if key == "tuned":
            out["free"] = list(tuned)
        elif key != "format":
            out[key] = value
        if key == "params":  # where a spec's to_dict writes its first extra entry
            out["format"] = GAINS_FORMAT
    return out


def main(argv: list | None = None) -> int:
    """The command line (module documentation).

    Parameters
    ----------
    argv : list of str or None, optional
        The paths; ``None`` reads ``sys.argv[1:]``. Default: ``None``.

    Returns
    -------
    int
        The exit code: 0 done, 2 refused or unreadable (the message on stderr).
    """
    paths = sys.argv[1:] if argv is None else list(argv)
    if not paths:
        print("usage: python -m fuzzyarm.tuning.upgrade_gains PATH [PATH ...]", file=sys.stderr)
        return 2
    files = []
    for arg in paths:
        path = Path(arg)
        files += sorted(path.rglob("*.json")) if path.is_dir() else [path]
    for path in files:
        try:
            doc = json.loads(path.read_text())
            new = upgrade(doc, str(path))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, ValueError) as exc:
            print(f"upgrade_gains: {exc}", file=sys.stderr)
            return 2
        if new is doc:
            print(f"{path}: format {doc.get('format', GAINS_FORMAT)}, left as it is")
            continue
        path.write_text(json.dumps(new, indent=2) + "\n")
        print(f"{path}: format 1 -> {GAINS_FORMAT} ({len(new['free'])} tuned gains, each now once)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
