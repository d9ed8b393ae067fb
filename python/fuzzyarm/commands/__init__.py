"""The subcommands of ``fuzzyarm``, one module each and all of one shape.

Each module has ``register(commands)``, which adds its parser to the argparse sub-parsers
(``fuzzyarm.cli.build_parser``) with ``handler=run``, and ``run(args) -> int``, which calls the
library (``fuzzyarm.experiments.reproduce.run``, ``fuzzyarm.tuning.tune``, ``fuzzyarm.experiments.gains.tune_all``...)
and prints its results on stdout. A user error is raised as ``fuzzyarm.cli.UsageError`` (one
line, exit code 2, like argparse's own); progress goes to stderr through
``fuzzyarm.cli.progress_printer``. The command line lives here and nowhere else: the library
modules hold no argparse.
"""
