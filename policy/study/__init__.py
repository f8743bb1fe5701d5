"""``policy study``: the seed paper's study in one resumable command.

Modules: ``presets`` (tiny / cpu / paper), ``jobs`` (resumable units with done
markers and config hashes), ``stages`` (collect, train, eval, taskwise, specs),
``run`` (the whole study), ``report`` (study.json, tables, plots), ``findings``
(the paper's seven findings with verdicts), ``cli``.
"""
