"""carebook.commands — one module per CLI subcommand.

Each module offers ``HELP`` (one line), ``add_arguments(parser)`` and
``run(args) -> int`` (the exit code).  :mod:`carebook.cli` imports only the command
being run, so the CLI starts fast and heavy libraries load only when needed.
"""
