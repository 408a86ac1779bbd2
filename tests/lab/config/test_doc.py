"""The config reference (docs/config.md) is the schema's: generated, complete, and in step with the code."""

from __future__ import annotations

from pathlib import Path

from lab.cli import main
from lab.config.doc import reference_markdown

DOC = Path(__file__).resolve().parents[3] / "docs" / "config.md"


def test_docs_config_md_is_the_generated_reference():
    assert DOC.read_text() == reference_markdown(), (
        "docs/config.md is stale: run `navlab config --doc --out docs/config.md`"
    )


def test_reference_covers_every_registered_type_with_its_defaults():
    import controllers
    import robots
    import scenes
    from lab import policies, tasks

    text = reference_markdown()
    for field, reg in (
        ("scene", scenes.SCENES),
        ("robot", robots.ROBOTS),
        ("controller", controllers.CONTROLLERS),
        ("policy", policies.POLICIES),
        ("task", tasks.TASKS),
    ):
        for key in reg.keys():  # noqa: SIM118 (a Registry)
            assert f"### `{field}.type: {key}`" in text, (field, key)
    # values the hand-written table once got wrong come from the schema now
    assert "| `robot.multibody.raibert_gain` | float | `0.17` | >= 0, <= 1 |" in text
    assert "| `robot.mass` | float | `6.0` | >= 0.5, <= 500 | chassis mass [kg] |" in text
    for line in text.splitlines():
        if line.startswith("| `"):
            assert line.count(" | ") == 4, line  # five cells: no stray pipe splits a row


def test_navlab_config_doc_prints_it(capsys):
    assert main(["config", "--doc"]) == 0
    assert capsys.readouterr().out == reference_markdown()
