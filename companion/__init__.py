"""companion: vision-based optimal landing on a moving platform (Nakamura et al.)."""

__version__ = "0.1.0"
