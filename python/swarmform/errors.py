"""The exceptions of the swarmform Python API.

Every error the C++ libraries raise arrives as one of these (never as a bare RuntimeError):
bad input as InputError (a ValueError) carrying the file, the line and the one-line message
the command-line tool prints after ``error:``.
"""


class SwarmformError(Exception):
    """Base class of every swarmform exception (also: an output that could not be written)."""


class InputError(SwarmformError, ValueError):
    """Bad input: ``file:line: what is wrong (expected ...)``.

    Attributes: ``message`` (the whole line), ``file`` (the file or the option that was wrong),
    ``line`` (1-based; 0 when there is none), ``problem`` and ``expected`` (its parts).
    """

    def __init__(self, message, file="", line=0, problem="", expected=""):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = int(line)
        self.problem = problem or message
        self.expected = expected


class OutOfRangeError(SwarmformError, IndexError):
    """An index outside its range (an agent or obstacle that does not exist)."""


class InternalError(SwarmformError, RuntimeError):
    """A broken invariant inside swarmform (a bug: please report it)."""
