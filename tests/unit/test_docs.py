"""The documentation's structure: the README is a front page of at most 10 KB with its figure, and every
relative link of the README, CONTRIBUTING, CHANGELOG and docs/ resolves to a file (and, with #anchor, to
a heading of it, slugged as GitHub does). PAGES_TO_COME lists the pages other pages already link to that
are written with the work they document; each must be absent or present, nothing else may be missing."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", ROOT / "CONTRIBUTING.md", ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").glob("*.md"))]
PAGES_TO_COME = {ROOT / "docs" / "decisions.md"}  # the planner's decisions page (linked from planner.md)
LINK = re.compile(r"\]\(([^)\s]+)\)")


def _slug(heading: str) -> str:
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def _anchors(page: Path) -> set[str]:
    return {_slug(m.group(1)) for m in re.finditer(r"^#+ (.*)$", page.read_text(), re.M)}


def test_readme_is_a_front_page_with_its_figure():
    """At most 10 KB (10240 bytes, the size the front page is kept to) and its figure is committed."""
    readme = (ROOT / "README.md").read_text()
    assert len(readme.encode()) <= 10240
    figures = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", readme)
    assert figures and all((ROOT / f).is_file() for f in figures)


def test_relative_links_resolve():
    """Every relative link names an existing file (or a page of PAGES_TO_COME) and an existing heading."""
    broken = []
    for page in PAGES:
        for target in LINK.findall(page.read_text()):
            if target.startswith(("http://", "https://", "mailto:")):
                continue
            path, _, anchor = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            if not dest.exists():
                if dest not in PAGES_TO_COME:
                    broken.append(f"{page.relative_to(ROOT)}: {target}")
                continue
            if anchor and dest.suffix == ".md" and anchor not in _anchors(dest):
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such heading)")
    assert not broken, "\n".join(broken)
