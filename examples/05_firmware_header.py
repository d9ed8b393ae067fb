"""05. Headers for firmware: the arm and the fuzzy system as constexpr tables.

A microcontroller has no URDF parser, no .fis reader and often no heap. `models.to_header`
writes a header that rebuilds an arm (`make<float>()`), and `fuzzy.to_header` one that holds a
compiled fuzzy system's tables, in double, float or Q16.16 fixed point (for a core without an
FPU). 05_firmware_header.cpp runs the controller from such headers; examples/firmware is the
Cortex-M build that tests/test_embedded.py runs under QEMU.

    python examples/05_firmware_header.py [output folder]

Next: 06_the_1khz_step.cpp.
"""

from __future__ import annotations

import sys
from pathlib import Path

from fuzzyarm import fuzzy, models

out = Path(sys.argv[1] if len(sys.argv) > 1 else "example_output")
out.mkdir(parents=True, exist_ok=True)

(out / "ur5_model.hpp").write_text(models.to_header(models.ur5(), "ur5_model"))
rules = fuzzy.single_input_rule_base()  # the 7-rule system of the proposed controller
fuzzy.to_header(rules, out / "pd7_float.hpp", scalar="float", name="pd7_float")
fuzzy.to_header(rules, out / "pd7_fixed.hpp", scalar="fixed", name="pd7_fixed")
for path in sorted(out.glob("*.hpp")):
    text = path.read_text()
    print(f"{path.name}: {len(text.splitlines())} lines; {text.splitlines()[0]}")
