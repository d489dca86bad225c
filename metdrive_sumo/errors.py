"""The error contract: what the user got wrong is a :class:`UserError`; anything else is a bug.

`metdrive-sumo` prints a UserError (and an OS error on a path the user named) as one ``error:`` line
and exits with 2; any other exception shows its traceback. Every bad-input error class of the
project derives from UserError; internal invariants (criteria.CriteriaError, a training loss that
is no longer finite) do not. UserError is a ValueError, so Python callers may catch either.
"""


class UserError(ValueError):
    """Bad input: a command line, a file, a net, a route, a checkpoint or a configuration value."""


class ConfigError(UserError):
    """A configuration value outside what it may be (a field of one of the project's config dataclasses)."""
