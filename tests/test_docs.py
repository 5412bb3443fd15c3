"""Docs that cannot rot: the model-file example parses, the README links every reference page, CI runs the
README's test command."""

import re
from pathlib import Path

from turbobearing.model.loader import parse_model

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
MODEL_FILES = REPO / "docs" / "model-files.md"


def test_readme_example_model_parses():
    blocks = re.findall(r"```toml\n(.*?)```", MODEL_FILES.read_text(), re.S)
    full = next(b for b in blocks if "[model]" in b)
    m = parse_model(full, "README example")
    assert m.name == "example" and len(m.rotor.elements) == 12
    assert [b.name for b in m.bearings] == ["left", "right"]
    ring = m.bearings[1]
    assert len(ring.inner.axial_grooves) == 4 and ring.feed_holes.count == 4


def test_readme_test_command_is_what_ci_runs():
    ci = (README.parent / ".ci" / "run").read_text()
    cmd = next(line.strip() for line in ci.splitlines() if "pytest" in line and not line.strip().startswith("#"))
    assert cmd in README.read_text()


def test_readme_links_every_docs_page_and_each_link_exists():
    linked = set(re.findall(r"\]\((docs/[^)]+\.md)\)", README.read_text()))
    pages = {f"docs/{p.name}" for p in (REPO / "docs").glob("*.md")}
    assert linked == pages, f"unlinked: {sorted(pages - linked)}, missing: {sorted(linked - pages)}"
