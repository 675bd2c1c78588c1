#!/usr/bin/env python3
"""Checks that every relative link in the repository's Markdown files points to a file or folder
that exists (anchors are checked against the headings of the target page).

    python3 scripts/check_links.py [FILE.md ...]     (default: every tracked *.md file)

Exit code 1 lists the broken links. Links to web addresses are not checked."""
import re
import subprocess
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
link = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")


def anchors(page: Path):
    out = set()
    for line in page.read_text(encoding="utf-8").splitlines():
        m = re.match(r"#+\s+(.*)", line)
        if m:
            text = re.sub(r"[`*$\\]", "", m.group(1).strip().lower())
            out.add(re.sub(r"\s", "-", re.sub(r"[^\w\s-]", "", text)))
    return out


def strip_code(text: str) -> str:
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return re.sub(r"`[^`\n]*`", "", text)


files = [Path(f) for f in sys.argv[1:]] or [root / f for f in subprocess.run(
    ["git", "ls-files", "*.md"], cwd=root, capture_output=True, text=True, check=True).stdout.split()]
bad = []
for md in files:
    md = md.resolve()
    for m in link.finditer(strip_code(md.read_text(encoding="utf-8"))):
        target = m.group(1) or m.group(2)
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        dest = (md.parent / path).resolve() if path else md
        if not dest.exists():
            bad.append(f"{md.relative_to(root)}: {target} (no such file)")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            bad.append(f"{md.relative_to(root)}: {target} (no such heading)")
for b in bad:
    print(b)
print(f"check_links: {len(files)} files, {len(bad)} broken links")
sys.exit(1 if bad else 0)
