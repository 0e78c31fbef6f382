"""The appendix's provenance table is read from the search file's metadata."""

from gearmodel.paper import computing

META = {"code": "0123abcd0123abcd", "rules": "feedbeeffeedbeef", "seed": 7, "n": 8,
        "n_full": 2, "grid": {"n_omega": 30, "w_min": 1.0, "w_max": 3.1},
        "seconds": 150.0, "readings_computed": 3, "readings_cached": 6}


def test_provenance_rows_known_answer():
    rows = dict(computing.provenance_rows(META))
    assert rows == {
        "code version (hash of the computational sources)": "`0123abcd0123abcd`",
        "rules version (hash of the judges and their thresholds)": "`feedbeeffeedbeef`",
        "seed of the Sobol design": "7",
        "readings": "9 (the book's default and 8 drawn)",
        "judged on every searched section": "the default and the first 2",
        "frequencies per diagram": "30, $\\omega_h^*$ in [1, 3.1]",
        "wall time of the run that wrote the file": "2 min",
        "readings computed by that run": "3",
        "readings read from the results cache": "6",
        "readings in the file": "9",
    }


def test_provenance_markdown_is_a_pipe_table_of_the_rows():
    text = computing.provenance_markdown(META)
    lines = text.splitlines()
    assert lines[:2] == ["| what | value |", "|---|---|"]
    assert lines[-1] == "| readings in the file | 9 |"
    assert len(lines) == 2 + len(computing.provenance_rows(META))


def test_provenance_rows_count_the_claims_of_the_sections():
    rows = dict(computing.provenance_rows(META, {"3.1": ("B1", "B2"), "3.2": ("K1",)}))
    assert rows["judged on every searched section"] == (
        "the default and the first 2: all 3 claims of sections 3.1, 3.2 (the others: "
        "section 3.1's 2)")
