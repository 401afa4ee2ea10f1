"""What a notebook cell finds in a Jupyter kernel, for tests that run cells with ``exec``.

IPython puts ``display`` among the builtins of a kernel; the grade cells call it
(``display(feedback)``: a bare last expression would be read by nbgrader as a score).
"""

from IPython.display import display


def kernel_namespace() -> dict:
    """A fresh namespace for ``exec``-ing notebook cells, with ``display`` as in a kernel."""
    return {"display": display}
