"""One module per `signalplan` subcommand; each exposes `register(subparsers)`.

The command line finds them here, so adding a command never edits a shared file.
"""
