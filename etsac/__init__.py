"""etsac: event-triggered soft actor-critic for AUV collision avoidance (2D and 3D)."""

__version__ = "0.1.0"
