#!/usr/bin/env python3
"""Folds a cargo-mutants outcomes.json into docs/mutants.md: one row per
file (replacing the row of any file this run covered), with the commit it
ran at, and the missed mutants by name. Rows of other files stay as they
were, with their own commits."""
import json
import re
import subprocess
import sys
from collections import defaultdict

outcomes_path, doc_path = sys.argv[1], sys.argv[2]
data = json.load(open(outcomes_path))
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
dirty = subprocess.run(["git", "status", "--porcelain", "--", "src", "tests"], capture_output=True, text=True).stdout.strip()
if dirty:
    commit += "+dirty"

counts = defaultdict(lambda: defaultdict(int))
missed = defaultdict(list)
for o in data["outcomes"]:
    scenario = o["scenario"]
    if not isinstance(scenario, dict) or "Mutant" not in scenario:
        continue
    m = scenario["Mutant"]
    f = m["file"]
    kind = {"CaughtMutant": "caught", "MissedMutant": "missed", "Unviable": "unviable", "Timeout": "timeout"}.get(o["summary"], "other")
    counts[f][kind] += 1
    if kind == "missed":
        missed[f].append(m["name"])

doc = open(doc_path).read()

def section(name):
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    a, b = doc.index(begin) + len(begin), doc.index(end)
    return a, b

a, b = section("table")
rows = {}
for line in doc[a:b].strip().splitlines()[2:]:
    cells = [c.strip() for c in line.strip("|").split("|")]
    rows[cells[0].strip("`")] = line
for f, c in counts.items():
    viable = c["caught"] + c["missed"] + c["timeout"]
    share = f"{100.0 * (c['caught'] + c['timeout']) / viable:.1f} %" if viable else "–"
    total = sum(c.values())
    rows[f] = f"| `{f}` | {total} | {c['caught']} | {c['missed']} | {c['unviable']} | {c['timeout']} | {share} | {commit} |"
table = "\n| file | mutants | caught | missed | unviable | timeout | caught of viable | commit |\n|---|---|---|---|---|---|---|---|\n"
table += "\n".join(rows[k] for k in sorted(rows)) + "\n"
doc = doc[:a] + table + doc[b:]

a, b = section("missed")
old = {}
current = None
for line in doc[a:b].strip().splitlines():
    h = re.match(r"^### `(.*)`", line)
    if h:
        current = h.group(1)
        old[current] = []
    elif current and line.startswith("- "):
        old[current].append(line)
for f in counts:
    old[f] = [f"- `{n}`" for n in missed[f]]
text = "\n"
for f in sorted(old):
    if old[f]:
        text += f"### `{f}`\n\n" + "\n".join(old[f]) + "\n\n"
doc = doc[:a] + text + doc[b:]
open(doc_path, "w").write(doc)
for f in sorted(counts):
    print(rows[f])
