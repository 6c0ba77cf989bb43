"""The product stands alone: no tracked file points a reader to the working material
outside the repository (its folder name followed by a slash). This file is the one test
that names it on purpose."""

import subprocess

from conftest import ROOT

NEEDLE = "shared" + "/"


def test_no_file_points_outside_the_repository():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, check=True, capture_output=True,
                           text=True).stdout.split()
    hits = []
    for f in files:
        p = ROOT / f
        if not p.is_file():
            continue
        try:
            text = p.read_text()
        except UnicodeDecodeError:
            continue
        hits += [f"{f}:{i + 1}" for i, line in enumerate(text.splitlines()) if NEEDLE in line]
    assert not hits, f"files pointing outside the repository: {hits}"


def test_the_model_and_variable_docs_are_linked():
    readme = (ROOT / "README.md").read_text()
    lib = (ROOT / "crates/core/src/lib.rs").read_text()
    for text in (readme, lib):
        assert "docs/model.md" in text and "docs/variables.md" in text
    assert (ROOT / "docs/model.md").is_file()

