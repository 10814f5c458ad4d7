"""The lessons' display helpers: Markdown tables and verdicts on the paper's numbers."""
import pytest

from projlib.course import display


def test_markdown_table_has_a_header_a_rule_and_one_line_per_row():
    text = display.markdown_table(["a", "b"], [["1", "2"], ["3", "4"]])
    assert text.splitlines() == ["| a | b |", "| --- | --- |", "| 1 | 2 |", "| 3 | 4 |"]


def test_a_pipe_inside_a_cell_is_escaped_so_the_table_keeps_its_columns():
    text = display.markdown_table(["|(u, v)|", "x"], [["|a|", "b"]])
    header, _, row = text.splitlines()
    assert header == r"| \|(u, v)\| | x |"
    assert row.replace(r"\|", "").count("|") == 3


def test_an_already_escaped_pipe_is_not_escaped_twice():
    assert display.markdown_table([r"a \| b"], [["c"]]).splitlines()[0] == r"| a \| b |"


def test_a_row_of_the_wrong_length_is_an_error_naming_the_row():
    with pytest.raises(ValueError, match=r"rows\[1\] has 1 entries, the header has 2"):
        display.markdown_table(["a", "b"], [["1", "2"], ["3"]])


def test_verdict_allows_one_unit_of_the_last_quoted_digit():
    assert display.verdict(41.9, "41") == "holds"
    assert display.verdict(42.1, "41") == "**does not hold**"
    assert display.verdict(0.08995, "0.08994") == "holds"
