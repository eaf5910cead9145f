"""The one error type that reaches the user as a single line instead of a traceback."""


class UserError(Exception):
    """A problem with the user's input: the message names the file, row or field and what was expected."""
