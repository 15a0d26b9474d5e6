"""The exceptions prehensile raises. Each carries the field it is about as `path`."""


class Error(Exception):
    """Base of prehensile's errors. `path` names the field (a project-file path such as
    "fingers[0].joints[1].stiffness", an option such as "values"), or is empty."""

    def __init__(self, message: str, path: str = ""):
        super().__init__(message)
        self.message = message
        self.path = path


class ProjectError(Error, ValueError):
    """A project that cannot be read: a missing file, bad JSON, a value the model refuses."""


class ParameterError(Error, ValueError):
    """A parameter path that does not exist, or a value or option that is refused."""


class AnalysisError(Error, RuntimeError):
    """An operation without a result: forces that cannot balance, a hand that cannot close."""


class WriteError(Error, OSError):
    """A file that could not be written; any existing file is left as it was."""
