"""The errors cae_explore raises on purpose. Anything else escaping the core is a bug."""


class CaeError(Exception):
    """Base class of every documented cae_explore error."""


class ParameterError(CaeError, ValueError):
    """A parameter is missing, of the wrong type, or out of its documented range."""


class WorldError(CaeError, ValueError):
    """A world file cannot be used. The message names the file, the key and the problem."""

    def __init__(self, path, key, problem):
        self.path, self.key, self.problem = str(path), key, problem
        where = f"{self.path}: {key}" if key else self.path
        super().__init__(f"{where}: {problem}")

    def __reduce__(self):
        # Rebuilt from the three fields (the default would call __init__ with the message
        # alone): a worker process of the benchmark hands its error back to the parent.
        return type(self), (self.path, self.key, self.problem)


class MapImageError(CaeError, ValueError):
    """An occupancy image (PGM or PNG) cannot be decoded."""
