"""atheris harness for the Python .fis reader (fuzzyarm.fuzzy.System.from_fis, what load_fis
calls): every input gives a System or ValueError, never another exception or a crash.

    python tests/fuzz/fuzz_fis_atheris.py -max_total_time=60 -timeout=10 tests/fuzz/corpus/fis
"""

import sys

import atheris

with atheris.instrument_imports():
    from fuzzyarm import fuzzy


def test_one_input(data: bytes) -> None:
    text = data.decode("utf-8", errors="replace")
    try:
        system = fuzzy.System.from_fis(text)
    except ValueError as exc:
        assert str(exc), "ValueError without a message"
        return
    try:
        fuzzy.System.from_fis(system.to_fis()) if hasattr(system, "to_fis") else None
    except ValueError as exc:
        raise AssertionError(f"a parsed system does not read back: {exc}") from None


def main() -> None:
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
