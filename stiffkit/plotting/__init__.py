"""Matplotlib drawings of mechanisms, ellipses, maps and screw springs.

One module per subject; figures never compute stiffness themselves, they
call the package.
"""
