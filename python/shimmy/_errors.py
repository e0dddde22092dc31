"""_errors.py: the exceptions of the shimmy package and the mapping of the
library's shm_error onto them."""


class InputError(ValueError):
    """A bad input to a shimmy function. `input` names it (e.g. "sweep",
    "init", "params"); the message is the library's, with its suggestion
    where it has one."""

    def __init__(self, message, input=None, status=None):
        super().__init__(message)
        self.input = input
        self.status = status


class ParameterError(InputError):
    """A bad model parameter: an unknown name (the closest known name is
    suggested), a value outside its range, or an inconsistent set. `input` is
    the parameter's name where one is at fault."""


class ComputationError(RuntimeError):
    """The library could not compute the answer (an integrator failed, an
    iteration did not converge, a point of a study failed). `status` is the
    library's status code, the message its explanation."""

    def __init__(self, message, status=None):
        super().__init__(message)
        self.status = status
