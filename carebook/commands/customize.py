"""``carebook customize`` -- the issue's spelling of :mod:`carebook.commands.customise`."""

from carebook.commands.customise import HELP, add_arguments, run

__all__ = ["HELP", "add_arguments", "run"]
