"""The one exception type of the package: a case, an option or an FMU value that cannot be run."""


class ScreenFmuError(ValueError):
    """A user's mistake or a value an FMU refused; its text is the one line a command prints."""
