"""One module per ``vmpin`` subcommand: ``add_arguments(parser)`` and ``run(args) -> int``."""
