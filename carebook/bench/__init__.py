"""carebook.bench — benchmarks behind ``carebook bench TARGET``.

Each module ``carebook.bench.<target>`` offers ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``; it prints figures (or JSON with ``--json``) and takes a seed.
Speed targets live here, never in timed unit tests.
"""
