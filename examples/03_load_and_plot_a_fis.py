"""03. Load, evaluate and plot a .fis file.

fuzzyarm reads and writes MATLAB's and Octave's .fis files (hedges, expressions, old formats)
and evaluates them in C++ as MATLAB's evalfis does. Here the paper's 49-rule PD system is saved,
read back, evaluated on a grid, and drawn as MATLAB's plotmf and gensurf would.

    python examples/03_load_and_plot_a_fis.py [output folder]

Next: 04_your_urdf_against_pinocchio.py.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files, no window
import numpy as np
from fuzzyarm import fuzzy
from fuzzyarm.fuzzy import plots as fuzzyplot

out = Path(sys.argv[1] if len(sys.argv) > 1 else "example_output")
out.mkdir(parents=True, exist_ok=True)

fuzzy.save_fis(fuzzy.pd_rule_base(), out / "pd_rules.fis")
system = fuzzy.load_fis(out / "pd_rules.fis")  # any MATLAB or Octave file reads the same way
print(system)
print("first rule:", fuzzy.rule_text(system, 0))
grid = np.array([[e, de] for e in np.linspace(-1, 1, 5) for de in np.linspace(-1, 1, 5)])
print("output at (e, de) = (0.5, -0.25):", system.evaluate([0.5, -0.25]))
print("25 grid points in one C++ call, max |u|:", np.abs(system.evaluate_batch(grid)).max())

fuzzyplot.plotmf(system, path=out / "pd_rules_mf.png")
fuzzyplot.gensurf(system, path=out / "pd_rules_surface.png")
print("wrote", ", ".join(p.name for p in sorted(out.glob("pd_rules*"))))
