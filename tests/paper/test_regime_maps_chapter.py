"""Chapter 9's words on the regime maps: the opening sentences follow the maps' facts,
the captions and the per-row table read as the book shows them."""

import numpy as np

from gearmodel.paper import maps as map_study
from gearmodel.services.maps import RegimeMap, MapSettings

NAN = float("nan")


def _map(axis, values, rows):
    code = np.array(rows, dtype=np.int8)
    return RegimeMap(axis, np.asarray(values, float), np.linspace(1.0, 3.0, code.shape[1]),
                     code, np.zeros(code.shape, int), np.zeros(code.shape), np.zeros(code.shape),
                     {}, {})


def _maps(above):
    """A k_w map whose rows k_w >= 0.32 are chaotic (code 3) at the points ``above``
    and periodic (code 0) elsewhere, and a bearing map."""
    kw = _map("k_w", [0.0, 0.32, 0.4], [[0, 0, 0, 0], above, above])
    return {"k_w": kw, "bearing": _map("bearing", [0.5, 2.0], [[0, 0, 0, 3], [0, 0, 3, 3]])}


def test_the_opening_sentences_follow_the_maps():
    chaos_everywhere = _maps([3, 3, 3, 3])
    onsets = {"k_w": (np.array([185.94, 101.8, 101.8]), np.full(3, NAN)),
              "bearing": (np.array([158.8, 207.8]), np.full(2, NAN))}
    assert map_study.lead(chaos_everywhere, onsets) == (
        "At the paper's parameters sustained chaos sets in at $\\omega$ = 185.9, below "
        "the paper's safe limit of 213. The bearing stiffness, which the paper does not "
        "give, moves that onset between 158.8 and 207.8. Above $k_w = 0.32$ 100% of the "
        "frequencies are chaotic (0% below it): the maps support the paper's \"always "
        "chaos\" there.")
    half = _maps([3, 0, 3, 0])
    onsets = {"k_w": (np.array([NAN, 101.8, 101.8]), np.full(3, NAN)),
              "bearing": (np.array([NAN, NAN]), np.full(2, NAN))}
    assert map_study.lead(half, onsets) == (
        "At the paper's parameters the map finds no onset of sustained chaos, below or "
        "above the paper's safe limit of 213. Above $k_w = 0.32$ 50% of the frequencies "
        "are chaotic (0% below it): the maps do not support the paper's \"always chaos\" "
        "there.")
    onsets["k_w"][0][0] = 230.0
    assert map_study.lead(half, onsets).startswith(
        "At the paper's parameters sustained chaos sets in at $\\omega$ = 230.0, at or "
        "above the paper's safe limit of 213.")


def test_captions_and_the_table_read_as_the_book_shows_them():
    s = MapSettings(n_transient=300, n_points=24, lyap_transient=100, lyap_periods=200)
    omegas = np.linspace(1.0, 3.1, 36)
    assert map_study.caption("k_w", omegas, s) == (
        "Regime (a) and maximal exponent (b) over the paper's axis and $k_w$; white "
        "triangles: the onset of sustained chaos of each row. 36 frequencies w_h* = "
        "1–3.1; 300 transient periods, 24 section points; exponent over 200 periods after "
        "100; chaos when lambda > 0.002. Black: diverged.")
    assert map_study.caption("mu0", omegas, s).startswith(
        "Regime (a) and maximal exponent (b) over the paper's axis and the Coulomb mean "
        "friction coefficient $\\mu_0$ (friction switching with the mesh). 36 frequencies")
    m = {"bearing": _map("bearing", [0.5, 2.0], [[0, 0, 0, 3], [0, 0, 3, 3]])}
    onsets = {"bearing": (np.array([158.84, NAN]), np.array([NAN, 230.0]))}
    assert map_study.onsets_table(m, onsets) == (
        "| map | value | onset of sustained chaos (w) | first divergence (w) | chaotic "
        "share of the row |\n"
        "|---|---|---|---|---|\n"
        "| bearing | 0.5 | 158.8 | none | 25% |\n"
        "| bearing | 2 | none | 230.0 | 50% |")


def test_the_findings_refer_to_the_scorecard_by_its_label():
    m = dict(_maps([3, 3, 3, 3]), mu0=_map("mu0", [0.0, 0.2], [[0, 0, 0, 3], [0, 0, 0, 3]]))
    onsets = {"k_w": (np.array([185.9, 101.8, 101.8]), np.full(3, NAN)),
              "mu0": (np.array([185.9, 106.9]), np.full(2, NAN)),
              "bearing": (np.array([158.8, 207.8]), np.full(2, NAN))}
    text = map_study.findings_markdown(m, onsets)
    assert "the finer 1-D sweep of the {ref}`scorecard <ch-scorecard>`" in text
    assert "moves it by 49 units of the paper's axis" in text


def test_onset_rule_text_reads_the_rule_of_the_onset(monkeypatch):
    from gearmodel.paper import analysis
    from gearmodel.paper import maps as map_study
    assert "at least 50% of the next 10 grid frequencies" in map_study.onset_rule_text()

    def other(omega, regimes, window=20, share=0.75):
        return float("nan")
    monkeypatch.setattr(analysis, "chaos_onset", other)
    assert "at least 75% of the next 20 grid frequencies" in map_study.onset_rule_text()
