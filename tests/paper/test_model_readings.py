"""The registry of the model page's readings: the table it builds (cell for cell that of
the model notes), the numbering sentence read from the data, and the references by key."""

import re

import pytest

from gearmodel.paper import model_readings as mr

TWO = (mr.Reading("a", mr.NOTES, "x", "y", "—", "why"),
       mr.Reading("b", mr.CHOICE, "$|u|$", "z", "`b=`", "because"))


def _cells(line):
    """The cells of a table row, split at unescaped pipes, escapes removed."""
    return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]


def _visible(text):
    """What a reader sees of a cell: a reference's text without its target."""
    return re.sub(r"\{ref\}`([^<`]+) <[^>]+>`", r"\1", text)


def test_table_of_two_readings():
    assert mr.table(TWO) == (
        "| # | the paper's text | our reading (default) | switch | reason |\n"
        "|---|---|---|---|---|\n"
        "| 1 | x | y | — | why |\n"
        "| 2 | $\\|u\\|$ | z | `b=` | because |")


def test_every_row_has_five_cells_and_keys_are_unique():
    lines = mr.table().splitlines()
    assert len(lines) == 2 + len(mr.READINGS)
    assert sum(r.source == mr.NOTES for r in mr.READINGS) == 24   # the model notes' count
    assert all(len(_cells(line)) == 5 for line in lines[2:])
    assert len({r.key for r in mr.READINGS}) == len(mr.READINGS)
    assert {r.source for r in mr.READINGS} == {mr.NOTES, mr.CHOICE}


def test_cells_read_as_the_model_notes_wrote_them():
    rows = {int(_cells(line)[0]): [_visible(c) for c in _cells(line)[1:]]
            for line in mr.table().splitlines()[2:]}
    assert rows[7] == ['$k_w$ "amplitude of the stiffness fluctuation", but inside the cosine',
                       "amplitude: $\\varepsilon + k_w$", '`kw_mode="phase"`',
                       "as a phase it shifts the stiffness alone, so it moves the relative phase of the "
                       "parametric and the external excitation; the k_w chapter computes "
                       "both readings"]
    assert rows[24] == ['"divergent and uncontrollable"',
                        "divergence = non-finite state or $|x_i| > 10^6$, its own regime",
                        "`bound=`", "whether the model diverges is computed, not assumed: the "
                        "time-varying stiffness admits parametric instability, and the "
                        "numerics chapter counts the runs that leave the bound"]
    assert rows[32][2] == "`forcing=`"


def test_numbering_sentence_is_read_from_the_data():
    assert mr.numbering_text() == (f"Numbers 1–24 are those of the model notes; "
                                   f"25–{len(mr.READINGS)} are choices this implementation "
                                   "had to make on top.")
    assert mr.numbering_text(TWO) == ("Number 1 is that of the model notes; 2 is a choice "
                                      "this implementation had to make on top.")
    assert mr.numbering_text(TWO[1:]) == ("Number 1 is a choice this implementation had "
                                          "to make.")
    assert mr.numbering_text(TWO + TWO[:1] + TWO[:1]) == (
        "Numbers 1, 3–4 are those of the model notes; 2 is a choice this implementation "
        "had to make on top.")
    assert mr.counts() == (24, len(mr.READINGS) - 24) and mr.counts(TWO) == (1, 1)


def test_ref_and_number_by_key():
    assert mr.ref("kw_phase") == "{ref}`reading 7 <tab-model-readings>`"
    assert mr.number("b", TWO) == 2
    assert mr.refs("mesh_sign", "eccentric") == ("{ref}`reading 2 <tab-model-readings>`, "
                                                 "{ref}`reading 8 <tab-model-readings>`")
    with pytest.raises(ValueError, match="unknown reading 'nope'; known: a, b"):
        mr.ref("nope", TWO)


def test_note_numbers_are_those_of_the_table():
    assert all(mr.number(key) == n for n, key in mr.NOTE_KEYS.items())
    assert mr.link_notes("assumption (note 4); notes 15, 16; note 99") == (
        "assumption ({ref}`reading 4 <tab-model-readings>`); {ref}`reading 15 "
        "<tab-model-readings>`, {ref}`reading 16 <tab-model-readings>`; note 99")
