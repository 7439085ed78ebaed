"""ipywidgets slider panels for the chapters.

Thin by design: each panel calls the package's functions and redraws.
"""
