"""Every notebook in headless Chromium under a JupyterHub's URL (``/user/student/``, every
other host and port blocked): the ``hub`` cases of ``test_notebooks_in_browser.py``, whose
docstring says what each run asserts. A module of its own so that make test's
pytest-xdist workers (``--dist loadscope``: a module stays on one worker) share the two
halves of about 7 minutes each.
"""

from __future__ import annotations

import pytest

from test_notebooks_in_browser import _cases, check_notebook_run


@pytest.mark.browser
@pytest.mark.parametrize("notebook, lab, client", _cases("hub"), indirect=["lab"])
def test_notebook_runs_under_a_hub_url(lab, lab_page, notebook, client):
    check_notebook_run(lab, lab_page, notebook, client)
