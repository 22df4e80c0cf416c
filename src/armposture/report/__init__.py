"""The ``armposture reproduce`` report: sections contributed by each study."""

from .section import Comparison, Progress, Section

__all__ = ["Comparison", "Progress", "Section"]
