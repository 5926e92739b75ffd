"""What the catalog's modules share: the statuses, the commands, the default time limit."""

#: The exit statuses of the command line, per row.
OK, FAILURE, BAD_INPUT = 0, 1, 2

#: The commands a catalog asks (the columns of each: ``_run.FIELDS``).
COMMANDS = ("synthesize", "check", "regions", "fourth-finger", "polygon")

#: The seconds a synthesize part may search when its document sets no ``time_limit``.
DEFAULT_TIME_LIMIT = 60.0
