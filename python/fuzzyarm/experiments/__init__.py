"""The paper's experiments, built on the library (which never imports them).

* :mod:`~fuzzyarm.experiments.registry`: every controller of the comparisons and every
  experiment's tuning budget, defined once;
* :mod:`~fuzzyarm.experiments.gains`: the gains store: tuning alike (``fuzzyarm tune-all``),
  writing and loading the shipped files;
* :mod:`~fuzzyarm.experiments.steps`: the Pelican step experiment (the paper's);
* :mod:`~fuzzyarm.experiments.tracking`: fast tracking with a learned estimate of B + C;
* :mod:`~fuzzyarm.experiments.industrial`: the step experiment on an industrial arm;
* :mod:`~fuzzyarm.experiments.claims`, :mod:`~fuzzyarm.experiments.report`,
  :mod:`~fuzzyarm.experiments.figures`: verdicts, tables and figures;
* :mod:`~fuzzyarm.experiments.reproduce`: ``fuzzyarm reproduce``, all of it in one run.
"""
