"""Jobs that read and write files (layer L5): plain functions with explicit arguments, each returning a
result object a notebook can use; ``hybridloc.cli`` only parses arguments, calls them and prints.

- :mod:`~hybridloc.apps.replay`: one sequence through one method -> TUM files, metrics.json, figures.
- :mod:`~hybridloc.apps.kidnap`: the kidnapping experiment -> results.json, summary.md, summary.png.
- :mod:`~hybridloc.apps.evaluate`: a trained network on a split -> metrics.json, report.md, figures.
- :mod:`~hybridloc.apps.simulate`: a simulated dataset and its preview figures.
- :mod:`~hybridloc.apps.demo`: the built-in demo (``hybridloc replay --sequence demo``).
- :mod:`~hybridloc.apps.files`: JSON and PNG writers shared by the jobs (atomic).
"""
