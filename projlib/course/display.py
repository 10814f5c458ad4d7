"""Small display helpers for the lessons: Markdown tables and the paper's numbers' verdicts
(the Try-it checks are data in projlib.course.checks.tryit).

No physics here.  IPython is imported only when something is displayed, so
the module imports (and is tested) without a notebook.

>>> print(markdown_table(["a", "b"], [["1", "x | y"]]))
| a | b |
| --- | --- |
| 1 | x \\| y |
"""

DEG = "°"


def _cell(text):
    # a bare "|" would end the cell: escape it (an already escaped one stays)
    return str(text).replace("\\|", "|").replace("|", "\\|")


def markdown_table(header, rows):
    """A Markdown table as a string.

    Parameters
    ----------
    header : sequence of str
        Column titles.
    rows : sequence of sequences of str
        One list per row, as many entries as ``header``.

    Raises
    ------
    ValueError
        If a row has a different number of entries than the header.
    """
    header = [_cell(h) for h in header]
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for i, row in enumerate(rows):
        row = [_cell(c) for c in row]
        if len(row) != len(header):
            raise ValueError(f"rows[{i}] has {len(row)} entries, the header has {len(header)}")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def show_table(header, rows):
    """Display :func:`markdown_table` in a notebook (rendered as Markdown)."""
    from IPython.display import Markdown, display

    display(Markdown(markdown_table(header, rows)))


def verdict(computed, quoted):
    """Whether a number the paper quotes holds: within one unit of its last digit.

    >>> verdict(40.98, "41"), verdict(0.10504, "0.08994")
    ('holds', '**does not hold**')
    """
    unit = 10.0 ** -(len(quoted.split(".")[1]) if "." in quoted else 0)
    return "holds" if abs(computed - float(quoted)) <= unit else "**does not hold**"
