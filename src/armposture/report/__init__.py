"""The ``armposture reproduce`` report: sections contributed by each study.

The runner is :func:`armposture.report.reproduce.reproduce` (imported on use: it
pulls in the studies); the page is rendered by :mod:`armposture.report.html`.
"""

from .section import Comparison, PostureScene, Progress, Section

__all__ = ["Comparison", "PostureScene", "Progress", "Section"]
