"""Turn a chapter's citations into footnote citations (one bibliography per page).

sphinxcontrib-bibtex warns when a key appears in two ``{bibliography}``
blocks, and the book builds with warnings as errors; ``{footcite}`` with a
``{footbibliography}`` at the end of each chapter gives every chapter its own
reference list without duplicates.  usage: python tools/footcite.py NOTEBOOK...
"""
import re
import sys

import nbformat

BLOCK = re.compile(r"```\{bibliography\}[^`]*```", re.S)

for path in sys.argv[1:]:
    nb = nbformat.read(path, as_version=4)
    changed = False
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        src = cell.source.replace("{cite}`", "{footcite}`").replace("{cite:p}`", "{footcite}`").replace("{cite:t}`", "{footcite:t}`")
        src = BLOCK.sub("```{footbibliography}\n```", src)
        if src != cell.source:
            cell.source, changed = src, True
    if changed:
        nbformat.write(nb, path)
        print("converted", path)
