"""Typical wrong answers per notebook, for the nbgrader cycle test (issue 11).

For each notebook: answer cell ``grade_id`` -> ``(source, diagnosis)``. The test takes the
complete notebook, puts ``source`` in that answer cell (everything else keeps its
solution), autogrades it as a submission and requires partial marks (more than 0, less
than full) and ``diagnosis`` (a sentence of the checker's message, verbatim) in the
feedback HTML. One entry per notebook is the minimum; add the mistake students really make.
"""

WRONG_ANSWERS: dict[str, dict[str, tuple[str, str]]] = {
    # "02_homogeneous_matrices.ipynb": {
    #     "nb02-ex1-answer": (
    #         "M1 = gt.row_vector_form(gt.compose(gt.translate(1, 0, -2), "
    #         "gt.rotate_y(np.radians(30)), gt.scale(2, 1, 1)))",
    #         "did you use row vectors",
    #     ),
    # },
}
