"""The paper's results: closed forms (formulas.py), the run-up model of Sec. 4
(runup.py) and the derived perturbation series (perturbation.py, which imports
sympy; perturbation_table.py is its generated table).

Public as ``projlib.formulas``, ``projlib.runup`` and ``projlib.perturbation``.
"""
