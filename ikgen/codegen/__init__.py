"""Printers: turn a solution plan into source code through the Jinja templates."""
