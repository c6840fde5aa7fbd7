"""Batch site simulation: many sites (and sweeps of their options) planned and simulated in parallel.

``site.py`` reads site files, ``runner.py`` runs them on an engine, ``report.py`` writes each
site's self-contained HTML report and ``summary.py`` the cross-site summary.
"""
