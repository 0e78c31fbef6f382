"""gearmodel.viz.glue: names are checked before anything is glued; a glued figure is
closed and its caption stored under the caption key."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from gearmodel.viz import glue  # noqa: E402


def test_caption_key_appends_the_suffix():
    assert glue.caption_key("fig-paper-6") == "fig-paper-6-caption"


@pytest.mark.parametrize("bad", ["", "fig:6", "fig 6", "fig/6"])
def test_names_the_glue_roles_cannot_parse_are_refused(bad):
    with pytest.raises(ValueError, match="name must hold only"):
        glue.table(bad, "| a |\n|---|\n| 1 |")


def test_a_glued_figure_is_closed_and_its_caption_glued(monkeypatch):
    seen = []
    monkeypatch.setattr(glue, "_glue", lambda name, value: seen.append((name, value)))
    fig, _ = plt.subplots()
    glue.figure("fig-x", fig, "A *caption*")
    assert [n for n, _ in seen] == ["fig-x", "fig-x-caption"]
    assert seen[0][1] is fig and seen[1][1].data == "A *caption*"
    assert not plt.fignum_exists(fig.number)
