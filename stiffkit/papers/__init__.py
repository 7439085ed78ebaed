"""The papers' example machines and their printed numbers.

Printed numbers are kept here only to be *compared with*; every result the
book shows is computed by stiffkit.
"""
